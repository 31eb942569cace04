#pragma once
// Tiny skinned models built in code for the binding's edge cases: joints by name, parent and
// world position (metres, +Y up), every listed joint weighted by one vertex at its head.

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "skitter/assets/model.hpp"
#include "skitter/assets/scene_pose.hpp"

namespace skitter::rig::testing {

struct JointSpec {
  std::string name;
  std::string parent;  // "" for a root
  glm::vec3 world{0.0f};
  bool weighted = true;
};

inline assets::Model make_rig_model(const std::string& name, const std::vector<JointSpec>& joints) {
  assets::Model m;
  m.source_name = name;
  std::vector<glm::vec3> world;
  for (const JointSpec& j : joints) {
    assets::Node node;
    node.name = j.name;
    m.nodes.push_back(node);
    world.push_back(j.world);
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].parent.empty()) continue;
    const int p = m.find_node(joints[i].parent);
    m.nodes[i].parent = p;
    m.nodes[static_cast<std::size_t>(p)].children.push_back(static_cast<int>(i));
    m.nodes[i].trs.translation = world[i] - world[static_cast<std::size_t>(p)];
  }
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].parent.empty()) m.nodes[i].trs.translation = world[i];
  assets::Skin skin;
  assets::Primitive prim;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    skin.joints.push_back(static_cast<int>(i));
    skin.inverse_bind_matrices.push_back(glm::inverse(glm::translate(glm::mat4(1.0f), world[i])));
    if (!joints[i].weighted) continue;
    prim.positions.push_back(world[i]);
    prim.joints.push_back(glm::u16vec4(static_cast<unsigned short>(i), 0, 0, 0));
    prim.weights.push_back(glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
    prim.indices.push_back(static_cast<std::uint32_t>(prim.indices.size()));
  }
  prim.mode = assets::PrimitiveMode::kPoints;
  m.skins.push_back(skin);
  m.meshes.push_back({"skin", {prim}});
  assets::Node mesh_node;
  mesh_node.name = "mesh";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  m.nodes.push_back(mesh_node);
  assets::Scene scene;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].parent < 0) scene.root_nodes.push_back(static_cast<int>(i));
  m.scenes.push_back(scene);
  assets::order_scene_nodes(m);
  return m;
}

// One more vertex at `world` (bind pose), weighted wholly to `joint`: a paw below a leaf joint.
inline void add_vertex(assets::Model& m, const std::string& joint, const glm::vec3& world) {
  assets::Primitive& prim = m.meshes[0].primitives[0];
  prim.positions.push_back(world);
  prim.joints.push_back(glm::u16vec4(static_cast<unsigned short>(m.find_node(joint)), 0, 0, 0));
  prim.weights.push_back(glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
  prim.indices.push_back(static_cast<std::uint32_t>(prim.indices.size()));
}

// A two-bone leg from `hip` out along `out` (x sign) and down to the ground, knee up.
inline void add_leg(std::vector<JointSpec>& joints, const std::string& prefix,
                    const std::string& parent, const glm::vec3& hip, float side) {
  joints.push_back({prefix + "_1", parent, hip});
  joints.push_back({prefix + "_2", prefix + "_1", hip + glm::vec3(side * 0.2f, 0.1f, 0.0f)});
  joints.push_back({prefix + "_3", prefix + "_2", glm::vec3(hip.x + side * 0.35f, 0.0f, hip.z)});
}

// A leg from `hip` down to an ankle just above the ground, knee forward, whose foot branches
// into 3 toes of 2 bones each ("<prefix>_a_1".."<prefix>_c_2"), fanned out forward along the
// ground: a (outer, shortest), b (middle, longest), c (inner). `toe_y` lifts each toe's tip.
inline void add_toed_leg(std::vector<JointSpec>& joints, const std::string& prefix,
                         const std::string& parent, const glm::vec3& hip, float side,
                         const glm::vec3& toe_y = glm::vec3(0.0f)) {
  const glm::vec3 ankle(hip.x, 0.04f, hip.z);
  joints.push_back({prefix + "_hip", parent, hip});
  joints.push_back({prefix + "_knee", prefix + "_hip", {hip.x, 0.6f * hip.y, hip.z + 0.15f}});
  joints.push_back({prefix + "_ankle", prefix + "_knee", ankle});
  const char* names[] = {"a", "b", "c"};
  const float out[] = {0.5f, 0.0f, -0.5f};     // sideways per unit forward (x sign)
  const float reach[] = {0.08f, 0.1f, 0.08f};  // the tip's distance forward
  for (int t = 0; t < 3; ++t) {
    const std::string n = prefix + "_" + names[t];
    const glm::vec3 dir(side * out[t], 0.0f, 1.0f);
    joints.push_back(
        {n + "_1", prefix + "_ankle", glm::vec3(ankle.x, 0.02f, ankle.z) + 0.5f * reach[t] * dir});
    joints.push_back({n + "_2", n + "_1", glm::vec3(ankle.x, toe_y[t], ankle.z) + reach[t] * dir});
  }
}

}  // namespace skitter::rig::testing
