// Plain value types shared by the whole core: points in pattern space (2D) and in space (3D).
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace paperfold {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Tri = std::array<int, 3>;
using EdgeIds = std::array<int, 2>;

// A message about the input or the run that names what is wrong and where (an index, an edge).
struct Message {
  enum class Severity { Warning, Error };
  Severity severity = Severity::Error;
  std::string code;  // stable machine-readable class, e.g. "self_intersecting"
  std::string text;  // human-readable, names the element
  int index = -1;    // point or edge index the message is about, -1 if none
};

}  // namespace paperfold
