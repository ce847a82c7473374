#pragma once
// mps render: a picture of one particle frame without ParaView. Each particle
// is splatted as a shaded sphere (orthographic camera, z-buffer, Lambert plus
// a little specular light), coloured by a point array or by height, with a
// colour bar and the frame's time written into the image.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mps/io/vtu_reader.hpp"

namespace mps::app {

struct RenderOptions {
  std::string input;             ///< a run directory (particles.pvd) or one .vtu file
  std::string out;               ///< the PNG to write
  std::optional<double> time;    ///< the frame nearest to this time (directory input)
  std::string field = "height";  ///< point array (vectors: magnitude), "height" (y) or "none"
  std::string view = "3d";       ///< "3d" or "xy" (orthographic x-y: azimuth 0, elevation 0)
  double azimuth = 30;           ///< degrees about the vertical (y) axis; 0 looks along -z
  double elevation = 25;         ///< degrees above the horizontal plane
  double zoom = 1;               ///< 1 fits the frame (fluid and walls) into the image
  int width = 1200;
  int height = 900;
  double particle_scale = 1;         ///< sphere diameter as a multiple of the particle spacing
  bool walls = false;                ///< draw wall particles too (grey); dummies never
  std::vector<std::string> clip;     ///< "z<2.5", "x>1": keep only the particles that satisfy all
  std::optional<double> vmin, vmax;  ///< colour range (default: the displayed values')
  std::string colormap = "viridis";  ///< "viridis" or "coolwarm"
  std::string title;                 ///< extra text after the time in the top-left corner
  bool annotate = true;              ///< time, title and colour bar
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major, 3 bytes a pixel, row 0 at the top
  std::uint8_t* at(int x, int y) { return rgb.data() + 3 * (std::size_t(y) * width + x); }
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + 3 * (std::size_t(y) * width + x);
  }
};

/// The background colour of render_frame's images.
constexpr std::uint8_t kBackground[3] = {255, 255, 255};

/// What render_frame drew (for the console line and tests).
struct RenderInfo {
  std::size_t drawn = 0;      ///< particles splatted
  double spacing = 0;         ///< estimated particle spacing (m)
  double vmin = 0, vmax = 0;  ///< colour range used
  double scale = 0;           ///< pixels per metre
  /// Pixel (column, row) of a world point under the camera used.
  std::vector<double> camera;  ///< [centre x y z, right x y z, up x y z, scale, cx, cy]
};

/// The pixel a world point lands on under the camera recorded in info.
std::pair<double, double> project(const RenderInfo& info, double x, double y, double z);

/// Renders frame f. Throws std::invalid_argument for a bad option (unknown
/// field, bad clip expression) and std::runtime_error for an empty selection.
Image render_frame(const VtuFrame& f, const RenderOptions& o, RenderInfo* info = nullptr);

/// Writes an 8-bit RGB PNG (libpng); throws std::runtime_error on failure.
void write_png(const std::string& path, const Image& img);

/// The .vtu of directory/particles.pvd nearest in time to t (the last frame
/// when t is empty). Throws std::runtime_error when there is none.
std::string pick_frame(const std::string& directory, std::optional<double> t);

/// mps render: returns the process exit code (0, or 2 for bad input).
int render_command(const RenderOptions& o);

}  // namespace mps::app
