#include <gtest/gtest.h>

#include "ir/printer.h"
#include "ir/verifier.h"
#include "passes/fuse_transforms.h"
#include "passes/pipeline.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::module_from;

int count(const ir::Module& m, ir::Op op) {
  int n = 0;
  for (const ir::Node& node : m.nodes()) n += node.op == op;
  return n;
}

TEST(FuseTransforms, ChainBecomesOneAffineMap) {
  ir::Module m = module_from("group {\n position 1 2 3\n rotate 0 90 0\n group { scale 2\n sphere { position 1 0 0 } } }");
  EXPECT_EQ(count(m, ir::Op::Transform), 3);
  ir::Module fused = passes::fuse_transforms(m);
  EXPECT_TRUE(ir::verify(fused).empty());
  ASSERT_EQ(count(fused, ir::Op::Transform), 1);
  const ir::Node& t = fused.node(fused.root);
  ASSERT_EQ(t.op, ir::Op::Transform);
  EXPECT_DOUBLE_EQ(t.params[12], 2.0);
  // World point (1,2,3) + R(2*(1,0,0)): the sphere's centre must map to the local origin.
  // rotate 90 about Y maps +x to -z, so the centre is (1, 2, 3 - 2).
  double cx = 1, cy = 2, cz = 1;
  for (int row = 0; row < 3; ++row) {
    double q = t.params[row * 3] * cx + t.params[row * 3 + 1] * cy + t.params[row * 3 + 2] * cz + t.params[9 + row];
    EXPECT_NEAR(q, 0.0, 1e-12) << "row " << row;
  }
}

TEST(FuseTransforms, InverseTransformsCancelToIdentity) {
  ir::Module m = module_from("group { position 1 0 0\n sphere { position -1 0 0 } }");
  ir::Module fused = passes::fuse_transforms(m);
  EXPECT_EQ(count(fused, ir::Op::Transform), 0);
  EXPECT_EQ(fused.node(fused.root).op, ir::Op::Sphere);
}

TEST(FuseTransforms, SharedSubtreesStayShared) {
  ir::Module m = module_from("sphere { position 1 0 0 }\nunion sphere { position 1 0 0 }\nunion box { }");
  ir::Module fused = passes::fuse_transforms(m);
  EXPECT_EQ(count(fused, ir::Op::Sphere), 1);
  EXPECT_EQ(count(fused, ir::Op::Transform), 1);
}

TEST(Pipeline, VerifiesAfterEveryPassAndPrintsOnRequest) {
  ir::Module m = module_from("group { position 1 0 0\n sphere { } }");
  passes::PipelineOptions options;
  options.print_ir_after = {"lower", "fuse-transforms"};
  passes::PipelineResult r = passes::run_pipeline(m, options);
  EXPECT_TRUE(r.errors.empty());
  EXPECT_NE(r.dumps.find("; IR after lower\n"), std::string::npos);
  EXPECT_NE(r.dumps.find("; IR after fuse-transforms\n"), std::string::npos);
  EXPECT_EQ(ir::print(r.module), r.dumps.substr(r.dumps.find("; IR after fuse-transforms\n") + 27));
}

TEST(Pipeline, UnknownPassNameIsAnError) {
  passes::PipelineOptions options;
  options.print_ir_after = {"no-such-pass"};
  passes::PipelineResult r = passes::run_pipeline(module_from("sphere { }"), options);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("no-such-pass"), std::string::npos);
}

TEST(Pipeline, O0RunsNoPass) {
  ir::Module m = module_from("group { position 1 0 0\n sphere { position -1 0 0 } }");
  passes::PipelineOptions options;
  options.optimize = false;
  EXPECT_EQ(ir::print(passes::run_pipeline(m, options).module), ir::print(m));
}

TEST(Pipeline, EveryPassKeepsEveryExampleVerified) {
  for (const std::string& name : test::example_names()) {
    ir::Module m = module_from(test::read_file(std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf"));
    for (const passes::Pass& pass : passes::pass_pipeline()) {
      passes::PassContext context;
      m = pass.run(m, context);
      auto errors = ir::verify(m);
      EXPECT_TRUE(errors.empty()) << name << " after " << pass.name << ": " << (errors.empty() ? "" : errors[0]);
    }
  }
}

}  // namespace
}  // namespace sdfc
