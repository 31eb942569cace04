#include "skitter/rig/rig_binding.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "skitter/assets/scene_pose.hpp"
#include "skitter/assets/skinning.hpp"
#include "skitter/rig/glob.hpp"
#include "skitter/rig/rig_bind_error.hpp"

namespace skitter::rig {

namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr glm::vec3 kUp{0.0f, 1.0f, 0.0f};

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string metres(float v) {
  std::ostringstream out;
  out.precision(4);
  out << v << " m";
  return out.str();
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// The skeleton as the binder sees it: skin joints, their positions and their hierarchy.
struct Skeleton {
  const assets::Model* model = nullptr;
  int skin = -1;
  std::vector<int> node;          // per joint
  std::vector<std::string> name;  // per joint
  std::vector<glm::vec3> pos;     // world, bind pose
  std::vector<bool> weighted;     // per joint
  std::vector<bool> bone;         // weighted, or an unweighted tip of a weighted parent
  std::vector<int> parent;        // nearest ancestor joint, -1 for none
  std::vector<int> bone_parent;   // nearest ancestor bone, -1 for none
  std::vector<std::vector<int>> bone_children;
  std::vector<int> depth;            // joints above it
  std::vector<float> lowest_vertex;  // lowest skinned vertex it weighs most, +inf for none

  int count() const { return static_cast<int>(node.size()); }
  bool is_ancestor(int a, int j) const {
    for (int p = parent[static_cast<std::size_t>(j)]; p >= 0;
         p = parent[static_cast<std::size_t>(p)])
      if (p == a) return true;
    return false;
  }
  const glm::vec3& at(int j) const { return pos[static_cast<std::size_t>(j)]; }
};

int pick_skin(const assets::Model& model, std::vector<std::vector<bool>>& weighted) {
  weighted.assign(model.skins.size(), {});
  for (std::size_t s = 0; s < model.skins.size(); ++s)
    weighted[s].assign(model.skins[s].joints.size(), false);
  bool any_skinned_node = false;
  for (const assets::Node& n : model.nodes) {
    if (n.mesh < 0 || n.skin < 0) continue;
    any_skinned_node = true;
    auto& w = weighted[static_cast<std::size_t>(n.skin)];
    for (const assets::Primitive& p : model.meshes[static_cast<std::size_t>(n.mesh)].primitives) {
      if (!p.is_skinned()) continue;
      const std::size_t count = std::min(p.joints.size(), p.weights.size());
      for (std::size_t v = 0; v < count; ++v) {
        for (int k = 0; k < 4; ++k) {
          const std::size_t j = p.joints[v][k];
          if (p.weights[v][k] > kWeightEpsilon && j < w.size()) w[j] = true;
        }
      }
    }
  }
  if (!any_skinned_node) throw RigBindError(model.source_name, "no skin (no mesh node is skinned)");
  int best = -1;
  long best_count = 0;
  for (std::size_t s = 0; s < weighted.size(); ++s) {
    const long c = std::count(weighted[s].begin(), weighted[s].end(), true);
    if (c > best_count) {
      best_count = c;
      best = static_cast<int>(s);
    }
  }
  if (best < 0) {
    throw RigBindError(model.source_name,
                       "no skin with weights (no vertex is weighted to any joint)");
  }
  return best;
}

Skeleton build_skeleton(const assets::Model& model, std::vector<glm::mat4>& globals,
                        float& lowest_skinned_y) {
  std::vector<std::vector<bool>> weighted;
  Skeleton sk;
  sk.model = &model;
  sk.skin = pick_skin(model, weighted);
  const assets::Skin& skin = model.skins[static_cast<std::size_t>(sk.skin)];
  if (model.scenes.empty())
    throw RigBindError(model.source_name, "no scene to take a bind pose from");
  const int scene = model.default_scene >= 0 ? model.default_scene : 0;
  globals = assets::compute_global_transforms(model, scene, assets::make_rest_pose(model));

  const int n = static_cast<int>(skin.joints.size());
  std::vector<int> joint_of_node(model.nodes.size(), -1);
  for (int j = 0; j < n; ++j) {
    const int node = skin.joints[static_cast<std::size_t>(j)];
    joint_of_node[static_cast<std::size_t>(node)] = j;
    sk.node.push_back(node);
    sk.name.push_back(model.nodes[static_cast<std::size_t>(node)].name);
    const glm::mat4& g = globals[static_cast<std::size_t>(node)];
    if (!finite(g)) {
      throw RigBindError(
          model.source_name,
          "degenerate bind pose: joint " + quoted(sk.name.back()) + " has a non-finite transform");
    }
    if (static_cast<std::size_t>(j) < skin.inverse_bind_matrices.size() &&
        !finite(skin.inverse_bind_matrices[static_cast<std::size_t>(j)])) {
      throw RigBindError(model.source_name, "degenerate bind pose: joint " +
                                                quoted(sk.name.back()) +
                                                " has a non-finite inverse bind matrix");
    }
    sk.pos.push_back(glm::vec3(g[3]));
  }
  sk.weighted = weighted[static_cast<std::size_t>(sk.skin)];
  sk.parent.assign(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    for (int p = model.nodes[static_cast<std::size_t>(sk.node[static_cast<std::size_t>(j)])].parent;
         p >= 0; p = model.nodes[static_cast<std::size_t>(p)].parent) {
      if (joint_of_node[static_cast<std::size_t>(p)] >= 0) {
        sk.parent[static_cast<std::size_t>(j)] = joint_of_node[static_cast<std::size_t>(p)];
        break;
      }
    }
  }
  std::vector<int> child_count(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j)
    if (sk.parent[static_cast<std::size_t>(j)] >= 0)
      ++child_count[static_cast<std::size_t>(sk.parent[static_cast<std::size_t>(j)])];
  sk.bone.assign(static_cast<std::size_t>(n), false);
  for (int j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const int p = sk.parent[u];
    // Exporters often add an unweighted joint at a bone's tail (Maya/FBX "_end" joints): keep it
    // as the chain's tip when it is a leaf under a weighted bone.
    sk.bone[u] = sk.weighted[u] ||
                 (child_count[u] == 0 && p >= 0 && sk.weighted[static_cast<std::size_t>(p)]);
  }
  sk.bone_parent.assign(static_cast<std::size_t>(n), -1);
  sk.bone_children.assign(static_cast<std::size_t>(n), {});
  sk.depth.assign(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j) {
    for (int p = sk.parent[static_cast<std::size_t>(j)]; p >= 0;
         p = sk.parent[static_cast<std::size_t>(p)]) {
      ++sk.depth[static_cast<std::size_t>(j)];
      if (sk.bone[static_cast<std::size_t>(p)] && sk.bone_parent[static_cast<std::size_t>(j)] < 0)
        sk.bone_parent[static_cast<std::size_t>(j)] = p;
    }
    if (sk.bone[static_cast<std::size_t>(j)] && sk.bone_parent[static_cast<std::size_t>(j)] >= 0)
      sk.bone_children[static_cast<std::size_t>(sk.bone_parent[static_cast<std::size_t>(j)])]
          .push_back(j);
  }

  // The lowest skinned vertex, for --explain (and a check that the skinning is finite).
  // The lowest skinned vertex, and per joint the lowest vertex it weighs most: a leaf joint is a
  // bone's head, so the foot or paw it carries reaches further down than the joint itself.
  lowest_skinned_y = std::numeric_limits<float>::infinity();
  sk.lowest_vertex.assign(static_cast<std::size_t>(n), std::numeric_limits<float>::infinity());
  const std::vector<glm::mat4> joint_matrices =
      assets::compute_joint_matrices(model, sk.skin, globals);
  for (const assets::Node& node : model.nodes) {
    if (node.mesh < 0 || node.skin != sk.skin) continue;
    for (const assets::Primitive& p :
         model.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      if (!p.is_skinned()) continue;
      std::vector<glm::vec3> out(p.positions.size());
      assets::skin_vertices_cpu(p, joint_matrices, out, {});
      for (std::size_t v = 0; v < out.size(); ++v) {
        if (!std::isfinite(out[v].y)) continue;
        lowest_skinned_y = std::min(lowest_skinned_y, out[v].y);
        int k_max = 0;
        for (int k = 1; k < 4; ++k)
          if (p.weights[v][k] > p.weights[v][k_max]) k_max = k;
        const std::size_t j = p.joints[v][k_max];
        if (j < sk.lowest_vertex.size())
          sk.lowest_vertex[j] = std::min(sk.lowest_vertex[j], out[v].y);
      }
    }
  }
  return sk;
}

float chain_length(const Skeleton& sk, const std::vector<int>& joints) {
  float sum = 0.0f;
  for (std::size_t i = 1; i < joints.size(); ++i)
    sum += glm::distance(sk.at(joints[i - 1]), sk.at(joints[i]));
  return sum;
}

std::vector<std::string> names_of(const Skeleton& sk, const std::vector<int>& joints) {
  std::vector<std::string> out;
  for (const int j : joints) out.push_back(sk.name[static_cast<std::size_t>(j)]);
  return out;
}

// The joints the solver uses: coincident joints dropped, then, beyond kMaxLegBones bones, the
// interior joints nearest the line between their neighbours merged away (the chain's shape
// changes least). Returns indices into `joints`.
std::vector<int> solved_joints(const Skeleton& sk, const std::vector<int>& joints, float length) {
  std::vector<int> kept{0};
  for (int i = 1; i < static_cast<int>(joints.size()); ++i) {
    const bool coincident =
        glm::distance(sk.at(joints[static_cast<std::size_t>(kept.back())]),
                      sk.at(joints[static_cast<std::size_t>(i)])) < 1e-3f * length;
    if (!coincident) {
      kept.push_back(i);
    } else if (i == static_cast<int>(joints.size()) - 1 && kept.size() > 1) {
      kept.back() = i;  // keep the leaf itself
    }
  }
  while (static_cast<int>(kept.size()) > anim::kMaxLegBones + 1) {
    std::size_t best = 1;
    float best_d = std::numeric_limits<float>::infinity();
    for (std::size_t k = 1; k + 1 < kept.size(); ++k) {
      const glm::vec3 a = sk.at(joints[static_cast<std::size_t>(kept[k - 1])]);
      const glm::vec3 b = sk.at(joints[static_cast<std::size_t>(kept[k + 1])]);
      const glm::vec3 p = sk.at(joints[static_cast<std::size_t>(kept[k])]);
      const glm::vec3 ab = b - a;
      const float t =
          std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-20f), 0.0f, 1.0f);
      const float d = glm::distance(p, a + t * ab);
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return kept;
}

struct Candidate {
  std::vector<int> joints;  // top to leaf
  float length = 0.0f;
  std::string why;
  std::vector<std::vector<int>> toes;  // a foot's other toe chains, below its branching joint
};

// The toe chains below `ankle` (each from its first joint to its leaf) when `ankle` is a foot
// (rig_binding.hpp, step 2), else none.
std::vector<std::vector<int>> foot_toes(const Skeleton& sk, int ankle,
                                        const std::vector<int>& run) {
  const auto& children = sk.bone_children[static_cast<std::size_t>(ankle)];
  const float run_length = chain_length(sk, run);
  if (children.size() < 2) return {};
  std::vector<std::vector<int>> toes;
  for (const int c : children) {
    std::vector<int> toe{c};
    for (int j = c; !sk.bone_children[static_cast<std::size_t>(j)].empty();) {
      if (sk.bone_children[static_cast<std::size_t>(j)].size() != 1) return {};  // branched
      j = sk.bone_children[static_cast<std::size_t>(j)].front();
      toe.push_back(j);
    }
    std::vector<int> from_ankle{ankle};
    from_ankle.insert(from_ankle.end(), toe.begin(), toe.end());
    const float length = chain_length(sk, from_ankle);
    // Short against the leg (a pelvis's legs are not its toes) and nearly level (a tail's tip
    // fan or legs hanging from a long spine go down steeply; toes lie on the ground).
    const float fall = std::abs(sk.at(ankle).y - sk.at(toe.back()).y);
    if (!(length < kMaxToeFraction * run_length) || fall > kMaxToeSlope * length) return {};
    toes.push_back(std::move(toe));
  }
  return toes;
}

// How far the leaf joint stands above the lowest vertex it weighs most: the paw an exported leaf
// carries (exporters drop bone tails, so a paw's leaf joint is its wrist or ankle). Under 1% of
// the chain's length it is modelling noise, and 0.
float paw_clearance(const Skeleton& sk, const Candidate& c) {
  const int leaf = c.joints.back();
  const float clearance = sk.at(leaf).y - sk.lowest_vertex[static_cast<std::size_t>(leaf)];
  return std::isfinite(clearance) && clearance > 0.01f * c.length ? clearance : 0.0f;
}

// Unbranched runs of bones ending at a leaf; a foot's toes give one run, through its lowest toe.
std::vector<Candidate> leaf_chains(const Skeleton& sk) {
  std::vector<Candidate> out;
  std::vector<bool> foot_done(static_cast<std::size_t>(sk.count()), false);
  auto run_up = [&](std::vector<int>& chain, int from) {
    int p = from;
    for (; p >= 0; p = sk.bone_parent[static_cast<std::size_t>(p)]) {
      if (sk.bone_children[static_cast<std::size_t>(p)].size() != 1) break;
      chain.push_back(p);
    }
    return p;  // the branching joint that stopped the run, -1 at a root
  };
  for (int j = 0; j < sk.count(); ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (!sk.bone[u] || !sk.bone_children[u].empty()) continue;
    std::vector<int> chain{j};
    const int branch = run_up(chain, sk.bone_parent[u]);
    if (branch >= 0) {
      std::vector<int> run{branch};
      run_up(run, sk.bone_parent[static_cast<std::size_t>(branch)]);
      std::reverse(run.begin(), run.end());
      std::vector<std::vector<int>> toes = foot_toes(sk, branch, run);
      if (!toes.empty()) {
        if (foot_done[static_cast<std::size_t>(branch)]) continue;  // one candidate per foot
        foot_done[static_cast<std::size_t>(branch)] = true;
        // The lowest leaf stands on the ground; ties (within 0.1% of the run) go to the longest
        // toe, then to the first in skin order.
        const float eps = 1e-3f * chain_length(sk, run);
        auto toe_length = [&](const std::vector<int>& toe) {
          return glm::distance(sk.at(branch), sk.at(toe.front())) + chain_length(sk, toe);
        };
        std::size_t best = 0;
        for (std::size_t t = 1; t < toes.size(); ++t) {
          const float dy = sk.at(toes[t].back()).y - sk.at(toes[best].back()).y;
          if (dy < -eps || (dy <= eps && toe_length(toes[t]) > toe_length(toes[best]))) best = t;
        }
        Candidate c;
        c.joints = run;
        c.joints.insert(c.joints.end(), toes[best].begin(), toes[best].end());
        c.length = chain_length(sk, c.joints);
        c.why = "auto-detected (a foot at " + sk.name[static_cast<std::size_t>(branch)] +
                ": its lowest of " + std::to_string(toes.size()) + " toes)";
        toes.erase(toes.begin() + static_cast<std::ptrdiff_t>(best));
        c.toes = std::move(toes);
        out.push_back(std::move(c));
        continue;
      }
    }
    std::reverse(chain.begin(), chain.end());
    out.push_back({chain, chain_length(sk, chain), "auto-detected", {}});
  }
  return out;
}

// A leg named by patterns: each pattern's matches in hierarchy order, one chain in all.
Candidate named_chain(const Skeleton& sk, const std::vector<std::string>& patterns, int leg) {
  const std::string& model = sk.model->source_name;
  const std::string where = "rig leg " + std::to_string(leg) + ": ";
  std::vector<int> joints;
  for (const std::string& pattern : patterns) {
    std::vector<int> matches;
    for (int j = 0; j < sk.count(); ++j)
      if (glob_match(pattern, sk.name[static_cast<std::size_t>(j)]) &&
          std::find(joints.begin(), joints.end(), j) == joints.end())
        matches.push_back(j);
    if (matches.empty()) throw RigBindError(model, where + "no joint matches " + quoted(pattern));
    std::stable_sort(matches.begin(), matches.end(), [&](int a, int b) {
      return sk.depth[static_cast<std::size_t>(a)] < sk.depth[static_cast<std::size_t>(b)];
    });
    joints.insert(joints.end(), matches.begin(), matches.end());
  }
  for (std::size_t i = 1; i < joints.size(); ++i) {
    if (!sk.is_ancestor(joints[i - 1], joints[i])) {
      throw RigBindError(
          model, where + "the joints " + join_names(names_of(sk, joints)) + " are not one chain (" +
                     sk.name[static_cast<std::size_t>(joints[i])] + " is not below " +
                     sk.name[static_cast<std::size_t>(joints[i - 1])] + ")");
    }
  }
  if (joints.size() < 3) {
    throw RigBindError(model, where + "a leg needs at least 3 joints (2 bones), got " +
                                  join_names(names_of(sk, joints)));
  }
  return {joints, chain_length(sk, joints), "named by the creature file's rig section", {}};
}

// The horizontal axis across which the hips mirror best (the creature's left, up to sign).
glm::vec3 mirror_axis(const std::vector<glm::vec3>& hips, const Skeleton& sk, float leg_length) {
  glm::vec3 c(0.0f);
  for (const glm::vec3& h : hips) c += h;
  c /= static_cast<float>(hips.size());
  const float self_penalty = 0.25f * leg_length;
  std::vector<glm::vec3> bones;
  for (int j = 0; j < sk.count(); ++j)
    if (sk.weighted[static_cast<std::size_t>(j)]) bones.push_back(sk.at(j));
  // The hips must pair up (a hip that is its own mirror image costs self_penalty, so two legs
  // mirror across their bisector, not across the plane through both), and the whole skeleton
  // must mirror too (a head, an abdomen or a tail breaks front-back symmetry of the hips).
  auto cost = [&](float angle) {
    const glm::vec3 n(std::cos(angle), 0.0f, std::sin(angle));
    float sum = 0.0f;
    for (std::size_t i = 0; i < hips.size(); ++i) {
      const glm::vec3 r = hips[i] - 2.0f * glm::dot(hips[i] - c, n) * n;
      float best = glm::distance(r, hips[i]) + self_penalty;
      for (std::size_t j = 0; j < hips.size(); ++j)
        if (j != i) best = std::min(best, glm::distance(r, hips[j]));
      sum += best;
    }
    float skeleton = 0.0f;
    for (const glm::vec3& p : bones) {
      const glm::vec3 r = p - 2.0f * glm::dot(p - c, n) * n;
      float best = std::numeric_limits<float>::infinity();
      for (const glm::vec3& q : bones) best = std::min(best, glm::distance(r, q));
      skeleton += best;
    }
    return sum + skeleton * static_cast<float>(hips.size()) /
                     static_cast<float>(std::max<std::size_t>(bones.size(), 1));
  };
  auto extent_along = [&](const glm::vec3& f) {
    float lo = std::numeric_limits<float>::infinity();
    float hi = -lo;
    for (int j = 0; j < sk.count(); ++j) {
      if (!sk.bone[static_cast<std::size_t>(j)]) continue;
      const float d = glm::dot(sk.at(j), f);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    return hi - lo;
  };
  constexpr int kSteps = 360;
  std::vector<float> costs(kSteps);
  float min_cost = std::numeric_limits<float>::infinity();
  for (int i = 0; i < kSteps; ++i) {
    costs[static_cast<std::size_t>(i)] = cost(kPi * static_cast<float>(i) / kSteps);
    min_cost = std::min(min_cost, costs[static_cast<std::size_t>(i)]);
  }
  // Equally good mirrors (a rectangle of hips): forward is the skeleton's longer axis.
  const float tie = min_cost + 1e-3f * leg_length * static_cast<float>(hips.size()) + 1e-7f;
  float best_angle = 0.0f;
  float best_extent = -1.0f;
  for (int i = 0; i < kSteps; ++i) {
    if (costs[static_cast<std::size_t>(i)] > tie) continue;
    const float a = kPi * static_cast<float>(i) / kSteps;
    const glm::vec3 n(std::cos(a), 0.0f, std::sin(a));
    const float e = extent_along(glm::cross(n, kUp));
    if (e > best_extent * 1.001f) {
      best_extent = e;
      best_angle = a;
    }
  }
  // Refine around the chosen step.
  float refined = best_angle;
  float refined_cost = cost(best_angle);
  for (int k = -50; k <= 50; ++k) {
    const float a = best_angle + static_cast<float>(k) * (kPi / kSteps) / 50.0f;
    const float c2 = cost(a);
    if (c2 < refined_cost) {
      refined_cost = c2;
      refined = a;
    }
  }
  return glm::vec3(std::cos(refined), 0.0f, std::sin(refined));
}

glm::vec3 knee_direction(const std::vector<glm::vec3>& p, float length) {
  const glm::vec3 h = p.front();
  const glm::vec3 u = glm::normalize(p.back() - h);
  auto off_line = [&](const glm::vec3& k) { return (k - h) - glm::dot(k - h, u) * u; };
  glm::vec3 d = off_line(p[1]);
  if (glm::length(d) < 0.01f * length) {
    for (std::size_t i = 2; i + 1 < p.size(); ++i)
      if (glm::length(off_line(p[i])) > glm::length(d)) d = off_line(p[i]);
  }
  if (glm::length(d) < 0.01f * length) return glm::vec3(0.0f);  // straight: the solver's default
  return glm::normalize(d);
}

std::string vec_text(const glm::vec3& v) {
  std::ostringstream out;
  out.precision(3);
  out << "[" << v.x << ", " << v.y << ", " << v.z << "]";
  return out.str();
}

}  // namespace

BoundRig bind_rig(const assets::Model& model, const anim::RigBinding& names) {
  const std::string& mname = model.source_name;
  BoundRig rig;
  rig.model = mname;
  std::vector<glm::mat4> globals;
  const Skeleton sk = build_skeleton(model, globals, rig.lowest_skinned_y);
  rig.skin = sk.skin;
  for (int j = 0; j < sk.count(); ++j)
    if (!sk.weighted[static_cast<std::size_t>(j)])
      rig.ignored_joints.push_back(sk.name[static_cast<std::size_t>(j)]);

  glm::vec3 lo(std::numeric_limits<float>::infinity());
  glm::vec3 hi(-std::numeric_limits<float>::infinity());
  for (int j = 0; j < sk.count(); ++j) {
    if (!sk.bone[static_cast<std::size_t>(j)]) continue;
    lo = glm::min(lo, sk.at(j));
    hi = glm::max(hi, sk.at(j));
  }
  rig.size = glm::length(hi - lo);
  if (!std::isfinite(rig.size) || rig.size < 1e-6f) {
    throw RigBindError(mname, "degenerate bind pose (every bone is at one point)");
  }

  // --- Legs ---------------------------------------------------------------------------------
  std::vector<Candidate> legs;
  if (!names.leg_joints.empty()) {
    for (std::size_t i = 0; i < names.leg_joints.size(); ++i)
      legs.push_back(named_chain(sk, names.leg_joints[i], static_cast<int>(i)));
    float lowest = std::numeric_limits<float>::infinity();
    for (const Candidate& c : legs) lowest = std::min(lowest, sk.at(c.joints.back()).y);
    rig.ground_y = lowest;
  } else {
    std::vector<Candidate> chains = leaf_chains(sk);
    auto drop = [&](const Candidate& c) {
      return sk.at(c.joints.front()).y - sk.at(c.joints.back()).y;
    };
    float ground = std::numeric_limits<float>::infinity();
    for (const Candidate& c : chains)
      if (c.joints.size() >= 3 && drop(c) >= kMinDrop * c.length)
        ground = std::min(ground, sk.at(c.joints.back()).y);
    rig.ground_y = std::isfinite(ground) ? ground : lo.y;
    bool any_on_ground = false;
    for (Candidate& c : chains) {
      // On the ground: the leaf joint near the lowest leaf, or the leaf's own geometry near the
      // lowest skinned geometry (a paw whose bone head sits at the wrist).
      const float above = std::min(
          sk.at(c.joints.back()).y - rig.ground_y,
          sk.lowest_vertex[static_cast<std::size_t>(c.joints.back())] - rig.lowest_skinned_y);
      std::string reason;
      if (c.joints.size() == 1) {
        reason = "a single joint, no bone (a leg needs 2 or more bones)";
      } else if (c.joints.size() < 3) {
        reason = "only " + std::to_string(c.joints.size() - 1) + " bone" +
                 (c.joints.size() == 2 ? "" : "s") + " (a leg needs 2 or more)";
      } else if (drop(c) < kMinDrop * c.length) {
        reason = "does not go down to the ground (its leaf is " + metres(-drop(c)) +
                 " above its top, a leg's is below)";
      } else if (above > kGroundTolerance * c.length) {
        reason = "does not reach the ground (its leaf is " + metres(above) +
                 " above it, more than " +
                 std::to_string(static_cast<int>(kGroundTolerance * 100)) + "% of its length " +
                 metres(c.length) + ")";
      } else if (c.length < kMinLegFraction * rig.size) {
        any_on_ground = true;
        reason = "too short (" + metres(c.length) + ", under " +
                 std::to_string(static_cast<int>(kMinLegFraction * 100)) + "% of the rig's size " +
                 metres(rig.size) + ")";
      }
      if (reason.empty()) {
        legs.push_back(std::move(c));
      } else {
        // A rejected foot's other toes (a hand's fingers) are named with it.
        for (const std::vector<int>& toe : c.toes)
          reason += "; with the toe " + join_names(names_of(sk, toe));
        rig.rejected.push_back({names_of(sk, c.joints), reason});
      }
    }
    if (legs.empty()) {
      throw RigBindError(
          mname, any_on_ground ? "legs too short (every chain that reaches the ground is under " +
                                     std::to_string(static_cast<int>(kMinLegFraction * 100)) +
                                     "% of the rig's size " + metres(rig.size) + ")"
                               : "no legs found (no chain of 2 or more bones reaches the "
                                 "ground from above)");
    }
  }
  if (static_cast<int>(legs.size()) < anim::kMinLegs ||
      static_cast<int>(legs.size()) > anim::kMaxLegs) {
    throw RigBindError(mname, "found " + std::to_string(legs.size()) +
                                  " leg(s); a creature needs " + std::to_string(anim::kMinLegs) +
                                  " to " + std::to_string(anim::kMaxLegs));
  }

  // --- Body joint -----------------------------------------------------------------------------
  std::vector<bool> in_leg(static_cast<std::size_t>(sk.count()), false);
  for (const Candidate& c : legs)
    for (const int j : c.joints) in_leg[static_cast<std::size_t>(j)] = true;
  std::vector<glm::vec3> hips;
  for (const Candidate& c : legs) hips.push_back(sk.at(c.joints.front()));
  glm::vec3 centre(0.0f);
  for (const glm::vec3& h : hips) centre += h;
  centre /= static_cast<float>(hips.size());
  if (!names.body_joint.empty()) {
    std::vector<int> matches;
    for (int j = 0; j < sk.count(); ++j)
      if (glob_match(names.body_joint, sk.name[static_cast<std::size_t>(j)])) matches.push_back(j);
    if (matches.size() != 1) {
      throw RigBindError(
          mname,
          "rig body " + quoted(names.body_joint) +
              (matches.empty() ? " matches no joint"
                               : " matches " + std::to_string(matches.size()) + " joints (" +
                                     join_names(names_of(sk, matches)) + "); it must name one"));
    }
    rig.body_node = matches.front();
    rig.body_why = "named by the creature file's rig section";
  } else {
    int best = -1;
    int best_legs = 0;
    for (int j = 0; j < sk.count(); ++j) {
      const auto u = static_cast<std::size_t>(j);
      if (!sk.weighted[u] || in_leg[u]) continue;
      int under = 0;
      for (const Candidate& c : legs) under += sk.is_ancestor(j, c.joints.front()) ? 1 : 0;
      if (under > best_legs || (under == best_legs && under > 0 &&
                                sk.depth[u] > sk.depth[static_cast<std::size_t>(best)])) {
        best = j;
        best_legs = under;
      }
    }
    if (best >= 0) {
      rig.body_why = best_legs == static_cast<int>(legs.size())
                         ? "the deepest weighted joint that every leg hangs from"
                         : "the deepest weighted joint that the most legs (" +
                               std::to_string(best_legs) + " of " + std::to_string(legs.size()) +
                               ") hang from; the others are separate roots";
    } else {
      float best_d = std::numeric_limits<float>::infinity();
      for (int j = 0; j < sk.count(); ++j) {
        const auto u = static_cast<std::size_t>(j);
        if (!sk.weighted[u] || in_leg[u]) continue;
        const float d = glm::distance(sk.at(j), centre);
        if (d < best_d - 1e-6f * rig.size ||
            (d < best_d + 1e-6f * rig.size && best >= 0 &&
             sk.depth[u] < sk.depth[static_cast<std::size_t>(best)])) {
          best_d = d;
          best = j;
        }
      }
      rig.body_why =
          "the legs are separate roots: the weighted non-leg joint nearest the hips' centre";
    }
    if (best < 0)
      throw RigBindError(mname, "no body joint (every weighted joint is part of a leg)");
    rig.body_node = best;
  }
  rig.body_joint = sk.name[static_cast<std::size_t>(rig.body_node)];
  const int body_joint = rig.body_node;
  rig.body_node = sk.node[static_cast<std::size_t>(body_joint)];

  // --- Body frame, sides, pairs, order --------------------------------------------------------
  float mean_length = 0.0f;
  for (const Candidate& c : legs) mean_length += c.length;
  mean_length /= static_cast<float>(legs.size());
  glm::vec3 left = mirror_axis(hips, sk, mean_length);
  glm::vec3 forward = glm::cross(left, kUp);
  const bool facing_z = std::abs(forward.z) >= 0.2f;
  if ((facing_z && forward.z < 0.0f) || (!facing_z && forward.x < 0.0f)) {
    left = -left;
    forward = -forward;
  }
  rig.body_origin = centre;
  rig.body_orientation = glm::quat_cast(glm::mat3(left, kUp, forward));
  const glm::quat to_body = glm::conjugate(rig.body_orientation);
  auto body_space = [&](const glm::vec3& w) { return to_body * (w - centre); };
  rig.body_joint_local = body_space(sk.at(body_joint));
  // The feet stand where the lowest paw (or leaf) touches.
  rig.ground_y = std::numeric_limits<float>::infinity();
  for (const Candidate& c : legs)
    rig.ground_y = std::min(rig.ground_y, sk.at(c.joints.back()).y - paw_clearance(sk, c));
  rig.rest_height = centre.y - rig.ground_y;
  if (!(rig.rest_height > 1e-4f * rig.size)) {
    throw RigBindError(mname, "degenerate bind pose (the hips are not above the feet)");
  }

  const std::size_t n = legs.size();
  std::vector<float> lateral(n);
  std::vector<float> along(n);
  for (std::size_t i = 0; i < n; ++i) {
    lateral[i] = glm::dot(hips[i] - centre, left);
    along[i] = glm::dot(hips[i] - centre, forward);
  }
  std::vector<int> partner(n, -1);
  {
    struct Match {
      float d;
      std::size_t a, b;
    };
    std::vector<Match> matches;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        if (lateral[a] * lateral[b] >= 0.0f) continue;
        const glm::vec3 r = hips[a] - 2.0f * lateral[a] * left;
        matches.push_back({glm::distance(r, hips[b]), a, b});
      }
    std::sort(matches.begin(), matches.end(),
              [](const Match& x, const Match& y) { return x.d < y.d; });
    for (const Match& m : matches) {
      if (m.d > 0.25f * mean_length || partner[m.a] >= 0 || partner[m.b] >= 0) continue;
      partner[m.a] = static_cast<int>(m.b);
      partner[m.b] = static_cast<int>(m.a);
    }
  }
  // Groups (pairs or single legs), front to back; left before right.
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < n; ++i) {
    if (partner[i] >= 0 && static_cast<std::size_t>(partner[i]) < i) continue;
    std::vector<std::size_t> g{i};
    if (partner[i] >= 0) g.push_back(static_cast<std::size_t>(partner[i]));
    std::sort(g.begin(), g.end(),
              [&](std::size_t a, std::size_t b) { return lateral[a] > lateral[b]; });
    groups.push_back(g);
  }
  auto group_along = [&](const std::vector<std::size_t>& g) {
    float s = 0.0f;
    for (const std::size_t i : g) s += along[i];
    return s / static_cast<float>(g.size());
  };
  std::stable_sort(groups.begin(), groups.end(),
                   [&](const auto& a, const auto& b) { return group_along(a) > group_along(b); });

  for (const auto& g : groups) {
    const std::size_t first = rig.legs.size();
    const int row = static_cast<int>(&g - groups.data());
    for (const std::size_t i : g) {
      const Candidate& c = legs[i];
      BoundLeg leg;
      leg.joints = names_of(sk, c.joints);
      for (const int j : c.joints) leg.nodes.push_back(sk.node[static_cast<std::size_t>(j)]);
      leg.solved = solved_joints(sk, c.joints, c.length);
      if (leg.solved.size() < 3) {
        throw RigBindError(mname, "degenerate bind pose: the leg " + join_names(leg.joints) +
                                      " has fewer than 2 bones of non-zero length");
      }
      const float eps = 0.02f * mean_length;
      leg.side = lateral[i] > eps ? 1 : (lateral[i] < -eps ? -1 : 0);
      if (g.size() == 2) leg.pair = static_cast<int>(first + (rig.legs.size() == first ? 1 : 0));
      std::vector<glm::vec3> p;
      for (const int k : leg.solved)
        p.push_back(body_space(sk.at(c.joints[static_cast<std::size_t>(k)])));
      anim::LegLayout& layout = leg.layout;
      layout.bone_count = static_cast<int>(p.size()) - 1;
      layout.bone_lengths = {};
      leg.length = 0.0f;
      for (std::size_t b = 0; b + 1 < p.size(); ++b) {
        layout.bone_lengths[b] = glm::distance(p[b], p[b + 1]);
        leg.length += layout.bone_lengths[b];
      }
      layout.hip_local = p.front();
      layout.home_local = p.back();
      layout.tip_clearance = paw_clearance(sk, c);
      layout.home_local.y -= layout.tip_clearance;
      layout.knee_direction = knee_direction(p, leg.length);
      layout.coxa = false;  // a rig's first bone is a real joint, not a yaw-only spider coxa
      leg.hip_world = sk.at(c.joints.front());
      leg.foot_world = sk.at(c.joints.back());
      leg.rest_height = leg.hip_world.y - rig.ground_y;
      leg.why = c.why;
      for (const std::vector<int>& toe : c.toes) leg.toes.push_back(names_of(sk, toe));
      leg.row = row;
      rig.legs.push_back(std::move(leg));
    }
  }
  float sum = 0.0f;
  for (const BoundLeg& leg : rig.legs) sum += leg.length;
  rig.leg_length_mean = sum / static_cast<float>(rig.legs.size());
  return rig;
}

std::string explain(const BoundRig& rig) {
  std::ostringstream out;
  out.precision(4);
  out << "rig binding of " << rig.model << "\n";
  out << "  body joint: " << rig.body_joint << " (" << rig.body_why << ")\n";
  out << "  body frame: origin (the hips' centre) " << vec_text(rig.body_origin) << ", forward "
      << vec_text(rig.body_orientation * glm::vec3(0, 0, 1)) << ", left "
      << vec_text(rig.body_orientation * glm::vec3(1, 0, 0)) << " (world, bind pose)\n";
  out << "  ground: y = " << rig.ground_y
      << " (the lowest foot: a leg tip or the paw it carries; lowest skinned vertex y = "
      << rig.lowest_skinned_y << "), rest height " << metres(rig.rest_height) << ", size "
      << metres(rig.size) << "\n";
  out << "  legs: " << rig.legs.size() << ", mean length " << metres(rig.leg_length_mean) << "\n";
  for (std::size_t i = 0; i < rig.legs.size(); ++i) {
    const BoundLeg& leg = rig.legs[i];
    out << "  leg " << i << " ("
        << (leg.side > 0   ? "left"
            : leg.side < 0 ? "right"
                           : "middle")
        << ", "
        << (leg.pair >= 0 ? "mirrors leg " + std::to_string(leg.pair) : std::string("unpaired"))
        << ", row " << leg.row << " from the front): " << join_names(leg.joints) << "\n";
    out << "      " << leg.layout.bone_count << " bones";
    if (leg.solved.size() != leg.joints.size())
      out << " (solved joints merged from " << leg.joints.size() - 1 << " bones)";
    out << ", length " << metres(leg.length) << ", hip " << metres(leg.rest_height)
        << " above the ground, knee towards " << vec_text(leg.layout.knee_direction)
        << " (body space), " << leg.why << "\n";
    if (leg.layout.tip_clearance > 0.0f) {
      out << "      its tip carries a paw reaching " << metres(leg.layout.tip_clearance)
          << " lower: the tip is held that far above the foothold\n";
    }
    if (!leg.toes.empty()) {
      out << "      toes of leg " << i << " (unbound, they follow the foot's joint):";
      for (std::size_t t = 0; t < leg.toes.size(); ++t)
        out << (t == 0 ? " " : "; ") << join_names(leg.toes[t]);
      out << "\n";
    }
  }
  if (!rig.rejected.empty()) out << "  rejected chains:\n";
  for (const RejectedChain& r : rig.rejected)
    out << "    " << join_names(r.joints) << ": " << r.reason << "\n";
  if (!rig.ignored_joints.empty())
    out << "  ignored (no vertex weighted to them): " << join_names(rig.ignored_joints) << "\n";
  return out.str();
}

}  // namespace skitter::rig
