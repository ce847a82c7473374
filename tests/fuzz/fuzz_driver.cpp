// A stand-in for libFuzzer's main() where the compiler has no libFuzzer:
// runs every file of the corpus directories given on the command line, then
// random mutations of them (byte flips, insertions, deletions, splices and
// TOML tokens) until -max_total_time=SECONDS (default 60) has passed.
// -seed=N makes it reproducible; a failing input is written to
// ./crash-input before the run aborts on it (uncaught exception or signal).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::string g_current;

void save_current() {
  std::ofstream("crash-input", std::ios::binary) << g_current;
}

void run_one(const std::string& input) {
  g_current = input;
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

const char* const kTokens[] = {"[simulation]",
                               "[fluid]",
                               "[[geometry.fluid_box]]",
                               "[[geometry.container]]",
                               "[ppe]",
                               "[scheme]",
                               "[output]",
                               "dimension = 3",
                               "dimension = 2",
                               "particle_spacing = ",
                               "nan",
                               "inf",
                               "-inf",
                               "1e308",
                               "-1e-320",
                               "0",
                               "-1",
                               "9223372036854775807",
                               "\"",
                               "'''",
                               "\"\"\"",
                               "[",
                               "]",
                               "{",
                               "}",
                               ",",
                               "=",
                               "\n",
                               ".",
                               "min = [0.0, 0.0]",
                               "max = [1e300, 1e300]",
                               "true",
                               "1979-05-27T07:32:00Z",
                               "\\u0000",
                               "#",
                               "gravity = [0.0]",
                               "max_particles = 1",
                               "simulation.end_time=",
                               "geometry.fluid_box.0.max=[1,1]",
                               "\0",
                               "\xff\xfe"};

std::string mutate(std::string s, const std::vector<std::string>& corpus, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) {
    return n == 0 ? 0 : std::size_t(rng() % n);
  };
  const int edits = 1 + int(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    switch (rng() % 6) {
      case 0:  // flip a byte
        if (!s.empty()) s[pick(s.size())] ^= char(1 << (rng() % 8));
        break;
      case 1:  // random byte
        s.insert(pick(s.size() + 1), 1, char(rng() % 256));
        break;
      case 2: {  // delete a range
        if (s.empty()) break;
        const std::size_t at = pick(s.size());
        s.erase(at, 1 + pick(std::min<std::size_t>(16, s.size() - at)));
        break;
      }
      case 3: {  // insert a token
        const std::size_t k = pick(sizeof(kTokens) / sizeof(kTokens[0]));
        const std::string tok =
            kTokens[k][0] == '\0' ? std::string(1, '\0') : std::string(kTokens[k]);
        s.insert(pick(s.size() + 1), tok);
        break;
      }
      case 4: {  // splice a piece of another input
        const std::string& o = corpus[pick(corpus.size())];
        if (o.empty()) break;
        const std::size_t a = pick(o.size());
        s.insert(pick(s.size() + 1), o.substr(a, 1 + pick(64)));
        break;
      }
      case 5: {  // duplicate a line
        const std::size_t a = pick(s.size() + 1);
        const std::size_t b = s.find('\n', a);
        s.insert(a, s.substr(a, b == std::string::npos ? std::string::npos : b - a + 1));
        break;
      }
    }
  }
  if (s.size() > 8192) s.resize(8192);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  double max_time = 60;
  std::uint64_t seed = std::random_device{}();
  std::vector<std::string> corpus;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("-max_total_time=", 0) == 0) {
      max_time = std::atof(a.c_str() + 16);
    } else if (a.rfind("-seed=", 0) == 0) {
      seed = std::strtoull(a.c_str() + 6, nullptr, 10);
    } else if (a.rfind("-", 0) == 0) {
      std::cerr << "ignoring option " << a << "\n";
    } else if (std::filesystem::is_directory(a)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(a))
        if (e.is_regular_file()) {
          std::ifstream in(e.path(), std::ios::binary);
          std::stringstream ss;
          ss << in.rdbuf();
          corpus.push_back(ss.str());
        }
    } else {
      std::ifstream in(a, std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      corpus.push_back(ss.str());
    }
  }
  std::set_terminate([] {
    save_current();
    std::fputs("fuzz_case_reader: uncaught exception; input saved to ./crash-input\n", stderr);
    std::abort();
  });
  if (corpus.empty()) corpus.push_back("");
  for (const auto& c : corpus) run_one(c);
  std::mt19937_64 rng(seed);
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t runs = corpus.size();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
         max_time) {
    run_one(mutate(corpus[rng() % corpus.size()], corpus, rng));
    ++runs;
  }
  std::printf("fuzz_case_reader: %llu inputs (%zu from the corpus), seed %llu, no failure\n",
              static_cast<unsigned long long>(runs), corpus.size(),
              static_cast<unsigned long long>(seed));
  return 0;
}
