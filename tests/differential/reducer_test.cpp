// The reducer on a predicate that needs no GPU: it must keep what the
// predicate needs and drop everything else.
#include <gtest/gtest.h>

#include "reducer.h"

namespace sdfc::differential {
namespace {

TEST(Reducer, KeepsOnlyWhatTheFailureNeeds) {
  const std::string scene =
      "camera { position 0 1 -6; target 0 0 0 }\n"
      "material red { diffuse 0.8 0.1 0.1 }\n"
      "sphere { radius 0.75; position 1.25 0 0; material red }\n"
      "group {\n  box { size 0.5; rotate 10 20 30 }\n  torus { radius 1.5 0.25; blend smooth 0.3 }\n}\n"
      "subtract cylinder { radius 0.3; height 2 }\n";
  // "Fails" while the scene holds a torus blended smoothly.
  auto still_fails = [](const std::string& text) {
    return text.find("torus") != std::string::npos && text.find("blend smooth") != std::string::npos;
  };
  Reduction r = reduce_scene(scene, still_fails);
  EXPECT_TRUE(still_fails(r.scene)) << r.scene;
  EXPECT_EQ(r.scene.find("sphere"), std::string::npos) << r.scene;
  EXPECT_EQ(r.scene.find("cylinder"), std::string::npos) << r.scene;
  EXPECT_EQ(r.scene.find("camera"), std::string::npos) << r.scene;
  EXPECT_EQ(r.scene.find("box"), std::string::npos) << r.scene;
  EXPECT_EQ(r.scene.find("radius"), std::string::npos) << "the torus's own property goes too: " << r.scene;
  EXPECT_LT(r.scene.size(), scene.size() / 3);
  EXPECT_GT(r.accepted, 4);
}

TEST(Reducer, RoundsNumbersItCannotDrop) {
  auto still_fails = [](const std::string& text) { return text.find("radius") != std::string::npos && text.find("sphere") != std::string::npos; };
  Reduction r = reduce_scene("sphere { radius 0.7312345 }\n", still_fails);
  EXPECT_EQ(r.scene, "sphere { radius 0 }\n");
}

TEST(Reducer, LeavesAPassingSceneAlone) {
  Reduction r = reduce_scene("sphere { }\n", [](const std::string&) { return false; });
  EXPECT_EQ(r.scene, "sphere { }\n");
  EXPECT_EQ(r.attempts, 0);
}

}  // namespace
}  // namespace sdfc::differential
