// `limbmpc model` end to end: JSON content, and errors with exit codes.
#include <gtest/gtest.h>

#include "common/json.hpp"

#include "experiment/config/config.hpp"
#include "limb/linearisation.hpp"
#include "support/run_command.hpp"

namespace limbmpc {
namespace {

using testing::run_limbmpc;
using testing::TempDir;
using testing::write_text;

Eigen::MatrixXd matrix(const Json& rows) {
  Eigen::MatrixXd m(rows.size(), rows[0].size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c) m(r, c) = rows[r][c].get<double>();
  return m;
}

TEST(CliModel, PrintsTheLinearisationAsJson) {
  const auto r = run_limbmpc("model --q 0.628,0.385");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json json = Json::parse(r.out);

  const limb::LimbModel model(experiment::controller_limb(experiment::Config{}));
  limb::JointVector q(2);
  q << 0.628, 0.385;
  const limb::Linearisation lin = limb::linearise(model, q);
  // Shortest round-trip printing: the JSON reproduces the doubles exactly.
  EXPECT_EQ(matrix(json["dq_dxeq"]), Eigen::MatrixXd(lin.dq_dxeq));
  EXPECT_EQ(matrix(json["df_dxeq"]), Eigen::MatrixXd(lin.df_dxeq));
  EXPECT_EQ(matrix(json["J"]), Eigen::MatrixXd(model.contact_jacobian(q)));
  EXPECT_EQ(matrix(json["dg_dq"]), Eigen::MatrixXd(model.gravity_jacobian(q)));
  EXPECT_EQ(json["g"][0].get<double>(), model.gravity(q)[0]);
  EXPECT_EQ(json["x"].size(), 2u);
  EXPECT_EQ(json["x"][1][0].get<double>(), model.contact_points(q)[2]);
  EXPECT_EQ(json["normals"][0][1].get<double>(), model.contact_normals(q)[1]);
  EXPECT_EQ(json["tangents"][1][0].get<double>(), model.contact_tangents(q)[2]);
  EXPECT_EQ(json["parameters"]["links"][0]["mass"].get<double>(), 12.3);
  EXPECT_EQ(json["parameters"]["gravity_form"].get<std::string>(), "paper_eq20");
}

TEST(CliModel, UsesTheConfigsParameters) {
  TempDir dir;
  write_text(dir / "c.yaml",
             "leg:\n  gravity: 9.8\n"
             "paddles:\n  - {link: thigh, distance: 0.25, stiffness: 2000}\n"
             "  - {link: shank, distance: 0.15, stiffness: 500}\n"
             "model: {mass_scale: 1.15}\n");
  const auto r = run_limbmpc("model --config '" + (dir / "c.yaml").string() + "' --q 0.4,-0.2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json json = Json::parse(r.out);
  EXPECT_DOUBLE_EQ(json["parameters"]["links"][0]["mass"].get<double>(), 12.3 * 1.15);
  EXPECT_DOUBLE_EQ(json["parameters"]["contacts"][1]["distance"].get<double>(), 0.15);
  EXPECT_DOUBLE_EQ(json["parameters"]["contacts"][0]["stiffness"][0][0].get<double>(), 2000.0);
  EXPECT_DOUBLE_EQ(json["parameters"]["gravity"].get<double>(), 9.8);
}

TEST(CliModel, BadConfigNamesFileLineAndKeyAndExitsTwo) {
  TempDir dir;
  write_text(dir / "bad.yaml", "leg:\n  links:\n    - {name: thigh, length: 0.4, mass: -3, radius: 0.06}\n");
  const auto r = run_limbmpc("model --config '" + (dir / "bad.yaml").string() + "' --q 0.2,-0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("bad.yaml:3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("leg.links[0].mass"), std::string::npos) << r.err;
}

TEST(CliModel, WrongNumberOfAnglesExitsTwo) {
  const auto r = run_limbmpc("model --q 0.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--q needs 2 angles"), std::string::npos) << r.err;
  EXPECT_EQ(run_limbmpc("model --q 0.2,abc").exit_code, 2);
  EXPECT_EQ(run_limbmpc("model").exit_code, 2);
}

TEST(CliModel, SingularConfigurationExitsOneWithTheConditionNumber) {
  TempDir dir;
  // Both paddles under the thigh: nothing holds the shank up.
  write_text(dir / "one_paddle.yaml", "paddles:\n  - {link: thigh, distance: 0.2}\n  - {link: thigh, distance: 0.3}\n");
  const auto r = run_limbmpc("model --config '" + (dir / "one_paddle.yaml").string() + "' --q 0.3,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("condition number"), std::string::npos) << r.err;
}

TEST(CliModel, WorldPrintsTheLegMujocoSimulates) {
  const auto r = run_limbmpc("model --world --q 0.2,-0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json json = Json::parse(r.out);
  EXPECT_EQ(json["model"].get<std::string>(), "world");
  const Json& links = json["parameters"]["links"];
  // The shipped scene's masses (shank = shin 3.76 + foot 1.19 kg), and the
  // foot's centre of mass moving the shank's beyond mid-length, which the
  // config's cylinders (0.5) do not have.
  EXPECT_NEAR(links[0]["mass"].get<double>(), 12.3, 1e-9);
  EXPECT_NEAR(links[1]["mass"].get<double>(), 4.95, 1e-9);
  EXPECT_GT(links[1]["com_fraction"].get<double>(), 0.6);
  EXPECT_EQ(json["parameters"]["gravity_form"].get<std::string>(), "energy_gradient");
  // Contact radii come from ray casts against the simulated shapes.
  EXPECT_GT(links[0]["radius"].get<double>(), 0.06);
  EXPECT_NE(links[0]["radius"].get<double>(), 0.0618744);
  EXPECT_EQ(run_limbmpc("model --world --q 0.2").exit_code, 2);
}

}  // namespace
}  // namespace limbmpc
