// The animated glb read back with tinygltf: a morph target per frame that gives the frame, and an
// animation whose weights show frame k alone at k / fps.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <filesystem>
#include <unistd.h>

#include "core/animation/animation.h"
#include "core/examples/examples.h"
#include "io/animation_formats.h"

using namespace paperfold;

namespace {
const float* floats(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors[accessor];
  const auto& v = m.bufferViews[a.bufferView];
  return reinterpret_cast<const float*>(m.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset);
}
}  // namespace

TEST(AnimatedGlb, MorphTargetsGiveEachFrameAndTheWeightsShowItAtItsTime) {
  AnimatedExample ex = make_animated_example("rolling-cylinder", 48);
  AnimationOptions o;
  o.fps = 6;
  const AnimatedFold A = animate(ex.scene, ex.scene.settings, o);
  ASSERT_TRUE(A.ok);
  const size_t F = A.frames.size();
  ASSERT_EQ(F, 13u) << "2 s at 6 fps";
  const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_anim.glb")).string();
  ASSERT_EQ(io::write_animated_glb(path, A, "roll", o.fps), "");
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, path)) << err;
  ASSERT_EQ(m.meshes.size(), 1u);
  const auto& prim = m.meshes[0].primitives[0];
  ASSERT_EQ(prim.targets.size(), F) << "one morph target per frame";
  EXPECT_EQ(m.meshes[0].weights.size(), F);
  // base + target k = frame k, at every glTF vertex (through the welded ids).
  const auto& welded = m.meshes[0].extras.Get("paperfold_welded_vertex");
  const int base = prim.attributes.at("POSITION");
  const float* p = floats(m, base);
  for (size_t k = 0; k < F; k += 4) {
    const float* d = floats(m, prim.targets[k].at("POSITION"));
    ASSERT_EQ(m.accessors[prim.targets[k].at("POSITION")].count, m.accessors[base].count);
    EXPECT_FALSE(m.accessors[prim.targets[k].at("POSITION")].minValues.empty()) << "glTF requires bounds";
    for (size_t i = 0; i < m.accessors[base].count; ++i) {
      const Vec3 x(p[3 * i] + d[3 * i], p[3 * i + 1] + d[3 * i + 1], p[3 * i + 2] + d[3 * i + 2]);
      ASSERT_LT((x - A.frames[k][welded.Get(int(i)).GetNumberAsInt()]).norm(), 1e-4) << "frame " << k;
    }
  }
  // The animation: one weights channel; input k / fps, output one-hot rows.
  ASSERT_EQ(m.animations.size(), 1u);
  const auto& anim = m.animations[0];
  ASSERT_EQ(anim.channels.size(), 1u);
  EXPECT_EQ(anim.channels[0].target_path, "weights");
  EXPECT_EQ(anim.channels[0].target_node, 0);
  const auto& s = anim.samplers[anim.channels[0].sampler];
  ASSERT_EQ(m.accessors[s.input].count, F);
  ASSERT_EQ(m.accessors[s.output].count, F * F);
  const float* t = floats(m, s.input);
  const float* w = floats(m, s.output);
  for (size_t k = 0; k < F; ++k) {
    EXPECT_NEAR(t[k], double(k) / o.fps, 1e-6);
    for (size_t j = 0; j < F; ++j) EXPECT_EQ(w[k * F + j], j == k ? 1.f : 0.f);
  }
  std::filesystem::remove(path);
}
