// `limbmpc qp` end to end.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "cli/qp_file.hpp"
#include "common/yaml_reader.hpp"
#include "support/run_command.hpp"

namespace limbmpc {
namespace {

using testing::run_limbmpc;
using testing::TempDir;
using testing::write_text;

std::string hs35() { return std::string(LIMBMPC_SOURCE_DIR) + "/configs/qp/hs35.yaml"; }

TEST(CliQp, SolvesAYamlFileWithBothSolvers) {
  for (const char* solver : {"active_set", "nlopt"}) {
    const auto r = run_limbmpc("qp '" + hs35() + "' --solver " + solver);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const YAML::Node j = YAML::Load(r.out);
    EXPECT_EQ(j["status"].as<std::string>(), "optimal");
    EXPECT_EQ(j["solver"].as<std::string>(), solver);
    EXPECT_NEAR(j["x"][0].as<double>(), 4.0 / 3.0, 1e-6);
    EXPECT_NEAR(j["x"][2].as<double>(), 4.0 / 9.0, 1e-6);
    EXPECT_EQ(j["active"][0]["row"].as<int>(), 0);
    EXPECT_EQ(j["active"][0]["side"].as<std::string>(), "upper");
    EXPECT_LE(j["kkt"]["stationarity"].as<double>(), 1e-6);
    EXPECT_GE(j["solve_seconds"].as<double>(), 0.0);
  }
}

TEST(CliQp, ReadsJsonWithNullForUnbounded) {
  TempDir dir;
  write_text(dir / "p.json",
             R"({"H": [[2, 0], [0, 2]], "g": [-2, -5], "A": [[1, 2]], "l": [null], "u": [3], "lb": [0, null]})");
  const auto r = run_limbmpc("qp '" + (dir / "p.json").string() + "' --warm-start r0:upper");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node j = YAML::Load(r.out);
  // min (x1-1)^2 + (x2-2.5)^2 s.t. x1 + 2 x2 <= 3: x = (1, 2.5) - 0.6 (1, 2) = (0.4, 1.3).
  EXPECT_NEAR(j["x"][0].as<double>(), 0.4, 1e-12);
  EXPECT_NEAR(j["x"][1].as<double>(), 1.3, 1e-12);
  EXPECT_EQ(j["iterations"].as<int>(), 1);  // the warm start was right
  EXPECT_EQ(j["proximal_iterations"].as<int>(), 0);  // H is definite
}

TEST(CliQp, ReportsProximalRoundsForALinearProgram) {
  TempDir dir;
  // min -x1 - 2 x2 s.t. x1 + x2 <= 4, 0 <= x1 <= 3, x2 >= 0: x = (0, 4).
  write_text(dir / "lp.yaml",
             "H: [[0, 0], [0, 0]]\ng: [-1, -2]\nA: [[1, 1]]\nl: [-.inf]\nu: [4]\nlb: [0, 0]\nub: [3, .inf]\n");
  const auto r = run_limbmpc("qp '" + (dir / "lp.yaml").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node j = YAML::Load(r.out);
  EXPECT_NEAR(j["x"][1].as<double>(), 4.0, 1e-9);
  const int rounds = j["proximal_iterations"].as<int>();
  EXPECT_GE(rounds, 2);
  EXPECT_GE(j["iterations"].as<int>(), rounds);  // inner iterations, summed over the rounds
}

TEST(CliQp, InfeasibleProblemExitsOneAndSoftModeRelaxes) {
  TempDir dir;
  write_text(dir / "inf.yaml", "H: [[1]]\ng: [0]\nA: [[1], [1]]\nl: [1, -.inf]\nu: [.inf, -1]\n");
  const auto hard = run_limbmpc("qp '" + (dir / "inf.yaml").string() + "'");
  EXPECT_EQ(hard.exit_code, 1);
  EXPECT_EQ(YAML::Load(hard.out)["status"].as<std::string>(), "infeasible");
  const auto soft = run_limbmpc("qp '" + (dir / "inf.yaml").string() + "' --soft rows");
  ASSERT_EQ(soft.exit_code, 0) << soft.err;
  const YAML::Node j = YAML::Load(soft.out);
  EXPECT_EQ(j["status"].as<std::string>(), "optimal");
  double total = 0.0;
  for (const auto& r : j["relaxed"]) total += r["amount"].as<double>();
  EXPECT_NEAR(total, 2.0, 1e-6);  // x >= 1 and x <= -1: two units of violation in all
}

struct BadFile {
  const char* name;
  const char* text;
  const char* expected;
};

TEST(CliQp, MalformedFilesNameTheKeyAndExitTwo) {
  const BadFile cases[] = {
      {"ragged", "H: [[1, 0], [0]]\ng: [1, 1]\n", "H[1]: has 1 entries, expected 2"},
      {"wrong_g", "H: [[1, 0], [0, 1]]\ng: [1, 1, 1]\n", "H[0]: has 2 entries, expected 3"},
      {"l_above_u", "H: [[1]]\ng: [0]\nA: [[1]]\nl: [2]\nu: [1]\n", "l[0]: exceeds u[0]"},
      {"nan", "H: [[1]]\ng: [.nan]\n", "g[0]: must not be NaN"},
      {"unknown", "H: [[1]]\ng: [0]\nc: 3\n", "c: unknown key"},
      {"missing_g", "H: [[1]]\n", "g: is required"},
      {"short_l", "H: [[1]]\ng: [0]\nA: [[1], [2]]\nl: [0]\n", "l: has 1 entries, expected 2"},
      {"word", "H: [[1]]\ng: [one]\n", "g[0]: expected a number"},
      {"asymmetric", "H: [[1, 2], [0, 1]]\ng: [0, 0]\n", "H: must be symmetric"},
      {"lb_above_ub", "H: [[1]]\ng: [0]\nlb: [1]\nub: [0]\n", "lb[0]: exceeds ub[0]"},
      {"inf_in_H", "H: [[.inf]]\ng: [0]\n", "H[0][0]: must be finite"},
  };
  TempDir dir;
  for (const BadFile& c : cases) {
    const std::string path = (dir / (std::string(c.name) + ".yaml")).string();
    write_text(path, c.text);
    const auto r = run_limbmpc("qp '" + path + "'");
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << "\n  expected: " << c.expected << "\n  got: " << r.err;
    EXPECT_NE(r.err.find(path + ":"), std::string::npos) << c.name << ": " << r.err;
  }
}

// The same checks through nlohmann::json, with the line and column of the value.
TEST(CliQp, MalformedJsonFilesNameTheKeyLineAndColumn) {
  const BadFile cases[] = {
      {"ragged", R"({"H": [[1, 0], [0]], "g": [1, 1]})", ":1:16: H[1]: has 1 entries, expected 2"},
      {"l_above_u", "{\"H\": [[1]], \"g\": [0],\n \"A\": [[1]],\n \"l\": [2], \"u\": [1]}", ":3:8: l[0]: exceeds u[0]"},
      {"unknown", "{\"H\": [[1]],\n  \"g\": [0], \"c\": 3}", ":2:13: c: unknown key"},
      {"duplicate", R"({"H": [[1]], "g": [0], "g": [1]})", ":1:24: g: duplicate key"},
      {"missing_g", R"({"H": [[1]]})", ":1:1: g: is required"},
      {"string", R"({"H": [["1"]], "g": [0]})", ":1:9: H[0][0]: expected a number, got '1'"},
      {"bool", R"({"H": [[1]], "g": [true]})", ":1:20: g[0]: expected a number, got 'true'"},
      {"null_in_H", R"({"H": [[null]], "g": [0]})", ":1:9: H[0][0]: must be a number, not null"},
      {"overflow", "{\"H\": [[1]],\n \"g\": [1e400]}", ":2:8: g[0]: expected a number, got '1e400'"},
      {"deep", R"({"H": [[[[[[[[1]]]]]]]], "g": [0]})", ":1:9: H[0][0]: expected a number"},
      {"asymmetric", R"({"H": [[1, 2], [0, 1]], "g": [0, 0]})", ":1:7: H: must be symmetric"},
      {"top_list", "[1, 2]", ":1:1: <top>: expected a mapping with keys H, g, A, l, u, lb, ub"},
      {"syntax", "{\"H\": [[1]],\n \"g\": [0,]}", ":2:10: JSON syntax error: syntax error while parsing value"},
      {"trailing", "{\"H\": [[1]], \"g\": [0]}\n]", ":2:1: JSON syntax error:"},
      {"empty", "", ":1:1: JSON syntax error:"},
  };
  TempDir dir;
  for (const BadFile& c : cases) {
    const std::string path = (dir / (std::string(c.name) + ".json")).string();
    write_text(path, c.text);
    const auto r = run_limbmpc("qp '" + path + "'");
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(path + c.expected), std::string::npos) << c.name << "\n  expected: " << path << c.expected
                                                                 << "\n  got: " << r.err;
  }
}

TEST(QpText, JsonIsChosenByNameOrByALeadingBrace) {
  const std::string json = "\n  {\"H\": [[2]], \"g\": [1], \"lb\": [null], \"ub\": [3]}";
  for (const char* name : {"p.json", "p.txt", "<stdin>"}) {
    const qp::Problem p = cli::parse_qp_text(json, name);
    EXPECT_EQ(p.H(0, 0), 2.0) << name;
    EXPECT_EQ(p.ub[0], 3.0) << name;
    EXPECT_TRUE(std::isinf(p.lb[0]) && p.lb[0] < 0) << name;
  }
  // Flow-style YAML in a .yaml file stays YAML.
  EXPECT_EQ(cli::parse_qp_text("{H: [[2]], g: [1]}", "p.yaml").g[0], 1.0);
  try {
    cli::parse_qp_text("{H: [[2]], g: [1]}", "p.txt");
    ADD_FAILURE() << "unquoted keys accepted as JSON";
  } catch (const yaml::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("p.txt:1:2: JSON syntax error", 0), 0u) << e.what();
  }
}

TEST(QpText, YamlAndJsonGiveTheSameProblemAndTheSameErrors) {
  const qp::Problem y = cli::parse_qp_text(testing::read_text(hs35()), "hs35.yaml");
  const qp::Problem j = cli::parse_qp_text(
      R"({"H": [[4, 2, 2], [2, 4, 0], [2, 0, 2]], "g": [-8, -6, -4], "A": [[1, 1, 2]],
          "l": [null], "u": [3], "lb": [0, 0, 0], "ub": [null, null, null]})",
      "hs35.json");
  EXPECT_EQ(y.H, j.H);
  EXPECT_EQ(y.g, j.g);
  EXPECT_EQ(y.A, j.A);
  EXPECT_EQ(y.l, j.l);
  EXPECT_EQ(y.u, j.u);
  EXPECT_EQ(y.lb, j.lb);
  EXPECT_EQ(y.ub, j.ub);
  const auto error = [](const std::string& text, const std::string& name) {
    try {
      cli::parse_qp_text(text, name);
    } catch (const yaml::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("{\"H\": [[1]], \"g\": [1, 2]}", "e.json"), "e.json:1:8: H[0]: has 1 entries, expected 2");
  EXPECT_EQ(error("{\"H\": [[1]], \"g\": [1, 2]}", "e.yaml"), "e.yaml:1:8: H[0]: has 1 entries, expected 2");
  // An empty YAML file has no position of its own; it is reported at 1:1.
  EXPECT_EQ(error("", "e.yaml"), "e.yaml:1:1: <top>: expected a mapping with keys H, g, A, l, u, lb, ub");
  // Keys that are not strings are unknown keys, not a yaml-cpp conversion error.
  EXPECT_EQ(error("? [a]\n: 1\n", "e.yaml"), "e.yaml:1:3: <a list>: unknown key (expected H, g, A, l, u, lb, ub)");
  EXPECT_EQ(error("H: [[1]]\ng: [1]\ng: [2]\n", "e.yaml"), "e.yaml:3:1: g: duplicate key");
  // Subnormal numbers are numbers (std::stod rejected them).
  EXPECT_EQ(cli::parse_qp_text("H: [[1]]\ng: [1e-310]\n", "s.yaml").g[0], 1e-310);
}

TEST(CliQp, BadWarmStartExitsTwo) {
  EXPECT_EQ(run_limbmpc("qp '" + hs35() + "' --warm-start r7:upper").exit_code, 2);
  EXPECT_EQ(run_limbmpc("qp '" + hs35() + "' --warm-start x0:upper").exit_code, 2);
  EXPECT_EQ(run_limbmpc("qp '" + hs35() + "' --warm-start r0x:upper").exit_code, 2);  // was read as r0
  EXPECT_EQ(run_limbmpc("qp '" + hs35() + "' --warm-start r99999999999:upper").exit_code, 2);
  EXPECT_EQ(run_limbmpc("qp '" + hs35() + "' --solver osqp").exit_code, 2);
}

}  // namespace
}  // namespace limbmpc
