#include "walk_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "skitter/cli/args.hpp"
#include "skitter/core/quote.hpp"

namespace skitter::sim {

namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kLineLength = 24.0f;
constexpr float kSquareHalf = 3.0f;
constexpr float kCircleRadius = 4.0f;

// Yaw of a direction in the XZ plane (0 faces +Z, +pi/2 faces +X).
float heading_of(const glm::vec2& d) {
  return std::atan2(d.x, d.y);
}

// Square corners in the order the course visits them.
constexpr std::array<glm::vec2, 4> kSquare{
    glm::vec2(-kSquareHalf, -kSquareHalf), glm::vec2(kSquareHalf, -kSquareHalf),
    glm::vec2(kSquareHalf, kSquareHalf), glm::vec2(-kSquareHalf, kSquareHalf)};

float segment_distance(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
  const glm::vec2 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + ab * t));
}

}  // namespace

PathShape path_shape_from_name(std::string_view name) {
  if (name == "line") return PathShape::kLine;
  if (name == "square") return PathShape::kSquare;
  if (name == "circle") return PathShape::kCircle;
  if (name == "demo") return PathShape::kDemo;
  throw cli::UsageError("--path must be line, square, circle or demo (got " +
                        core::quoted_excerpt(name) + ")");
}

WalkPath::WalkPath(PathShape shape, float speed, float scale)
    : shape_(shape), speed_(speed), scale_(scale) {}

float WalkPath::course_length() const {
  switch (shape_) {
    case PathShape::kLine:
      return kLineLength * scale_;
    case PathShape::kSquare:
      return 8.0f * kSquareHalf * scale_;
    case PathShape::kCircle:
      return 2.0f * kPi * kCircleRadius * scale_;
    case PathShape::kDemo:
      return 0.0f;
  }
  return 0.0f;
}

glm::vec2 WalkPath::end() const {
  if (shape_ == PathShape::kLine) return glm::vec2(kLineLength / 2, 0.0f) * scale_;
  return start();
}

float WalkPath::half_extent() const {
  switch (shape_) {
    case PathShape::kLine:
      return kLineLength / 2 * scale_;
    case PathShape::kSquare:
      return kSquareHalf * scale_;
    case PathShape::kCircle:
      return kCircleRadius * scale_;
    case PathShape::kDemo:
      break;
  }
  float extent = 0.0f;
  for (const glm::vec2& p : polyline_) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
  return extent;
}

WalkPath::WalkPath(std::vector<glm::vec2> polyline)
    : shape_(PathShape::kDemo), polyline_(std::move(polyline)) {
  if (polyline_.empty()) polyline_.push_back(glm::vec2(0.0f));
}

PathSample WalkPath::sample(float seconds) const {
  PathSample unit = sample_unit(seconds);
  unit.position *= scale_;
  return unit;
}

// The course at scale 1 (lengths in the constants above), travelled at speed_ / scale_.
PathSample WalkPath::sample_unit(float seconds) const {
  const float s = std::max(0.0f, seconds) * speed_ / scale_;
  switch (shape_) {
    case PathShape::kLine: {
      const float along = std::min(s, kLineLength);
      return {glm::vec2(-kLineLength / 2 + along, 0.0f), kPi / 2};
    }
    case PathShape::kSquare: {
      const float side = 2 * kSquareHalf;
      const float lap = std::fmod(s, 4 * side);
      const int k = std::min(3, static_cast<int>(lap / side));
      const glm::vec2 a = kSquare[static_cast<std::size_t>(k)];
      const glm::vec2 b = kSquare[static_cast<std::size_t>((k + 1) % 4)];
      const float t = (lap - static_cast<float>(k) * side) / side;
      return {a + (b - a) * t, heading_of(b - a)};
    }
    case PathShape::kDemo:
      return {polyline_.front(), 0.0f};
    case PathShape::kCircle: {
      // From (R, 0) towards -Z first: p = R (cos a, -sin a), the direction the square goes.
      const float a = s / kCircleRadius;
      const glm::vec2 p(kCircleRadius * std::cos(a), -kCircleRadius * std::sin(a));
      const glm::vec2 tangent(-std::sin(a), -std::cos(a));
      return {p, heading_of(tangent)};
    }
  }
  return {};
}

float WalkPath::distance_to(const glm::vec2& p_scaled) const {
  if (shape_ == PathShape::kDemo) return distance_unit(p_scaled);
  return distance_unit(p_scaled / scale_) * scale_;
}

float WalkPath::distance_unit(const glm::vec2& p) const {
  switch (shape_) {
    case PathShape::kLine:
      return segment_distance(p, glm::vec2(-kLineLength / 2, 0), glm::vec2(kLineLength / 2, 0));
    case PathShape::kSquare: {
      float best = segment_distance(p, kSquare[3], kSquare[0]);
      for (std::size_t k = 0; k < 3; ++k)
        best = std::min(best, segment_distance(p, kSquare[k], kSquare[k + 1]));
      return best;
    }
    case PathShape::kCircle:
      return std::abs(glm::length(p) - kCircleRadius);
    case PathShape::kDemo: {
      float best = glm::length(p - polyline_.front());
      for (std::size_t k = 1; k < polyline_.size(); ++k) {
        best = std::min(best, segment_distance(p, polyline_[k - 1], polyline_[k]));
      }
      return best;
    }
  }
  return 0.0f;
}

}  // namespace skitter::sim
