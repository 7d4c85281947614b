// MPS export: the written file, read back by GLPK and by CBC and solved
// there, has the optimum our backend found on the in-memory model.
#include <gtest/gtest.h>

#include <Cbc_C_Interface.h>
#include <glpk.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include "exsched/mip/gap_model.hpp"
#include "exsched/mip/mps.hpp"
#include "exsched/mip/reference.hpp"
#include "exsched/mip/write_model.hpp"
#include "exsched/solvers/registry.hpp"
#include "random_gap.hpp"
#include "test_support.hpp"

namespace exsched::mip {
namespace {

double glpk_optimum_of_file(const std::string& path) {
  glp_term_out(GLP_OFF);
  glp_prob* p = glp_create_prob();
  EXPECT_EQ(glp_read_mps(p, GLP_MPS_FILE, nullptr, path.c_str()), 0);
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  EXPECT_EQ(glp_intopt(p, &parm), 0);
  const double v = glp_mip_obj_val(p);
  glp_delete_prob(p);
  return v;
}

double cbc_optimum_of_file(const std::string& path) {
  Cbc_Model* m = Cbc_newModel();
  Cbc_setLogLevel(m, 0);
  EXPECT_EQ(Cbc_readMps(m, path.c_str()), 0);
  Cbc_solve(m);
  EXPECT_TRUE(Cbc_isProvenOptimal(m));
  const double v = Cbc_getObjValue(m);
  Cbc_deleteModel(m);
  return v;
}

TEST(Mps, GapModelsReadBackByGlpkAndCbcHaveOurOptimum) {
  const auto dir = std::filesystem::temp_directory_path() / (std::string("exsched_mps_").append(std::to_string(::getpid())));
  std::filesystem::create_directories(dir);
  for (int k = 0; k < 10; ++k) {
    testing::GapShape g;
    g.visits = 4 + k % 6;
    g.integer_rewards = k % 2 == 0;
    const Problem p = testing::random_gap(60'000 + static_cast<std::uint64_t>(k), g);
    SolveOptions o;
    const Result ours = make_gap_solver("mip")->solve(p, o);
    ASSERT_EQ(ours.status, Status::optimal);
    const std::string path = (dir / (p.name + ".mps")).string();
    // Both start-time formulations that have an MPS form, and split
    // windows (window-split; the unwindowed visits always are): same optimum.
    const bool flow = k % 2 == 1;
    const bool split = k % 3 == 2;
    const std::string what = write_model_mps(p, path, flow ? "auto" : "big-m", split ? 0.3 : 0.0);
    EXPECT_NE(what.find(flow ? "gap orienteering model (time-flow" : "gap orienteering model (big-M"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find("visits split into copies") != std::string::npos, split) << what;
    // The file minimises the negated reward.
    EXPECT_NEAR(-glpk_optimum_of_file(path), ours.objective.at(0), 1e-6);
    EXPECT_NEAR(-cbc_optimum_of_file(path), ours.objective.at(0), 1e-6);
  }
  std::filesystem::remove_all(dir);
}

TEST(Mps, FormatCoversEveryRowAndBoundKind) {
  MipModel m;
  m.name = "kinds";
  const int a = m.add_col(1.0, -kInf, kInf, false, "free");
  const int b = m.add_col(-2.0, -kInf, 3.0, false, "upper only");
  const int c = m.add_col(0.5, 2.0, 2.0, false, "fixed");
  const int d = m.add_col(1.0, 0.0, 5.0, true, "int");
  m.lp.add_row(1.0, 1.0, {{a, 1.0}, {b, 1.0}}, "eq");
  m.lp.add_row(-kInf, 4.0, {{b, 1.0}, {d, 1.0}}, "le");
  m.lp.add_row(-1.0, kInf, {{a, 1.0}, {d, -1.0}}, "ge");
  m.lp.add_row(-2.0, 7.0, {{a, 1.0}, {c, 1.0}, {d, 1.0}}, "ranged");
  const std::string s = to_mps(m);
  for (const char* want : {" E eq", " L le", " G ge", " G ranged", "RANGES", " RNG ranged 9", " FR BND free",
                           " MI BND upper_only", " UP BND upper_only 3", " FX BND fixed 2", "'INTORG'",
                           "'INTEND'", " UP BND int 5", "ENDATA"})
    EXPECT_NE(s.find(want), std::string::npos) << "missing '" << want << "' in\n" << s;
  // And GLPK reads it to the same optimum as ours.
  const auto path = std::filesystem::temp_directory_path() / (std::string("exsched_kinds_").append(std::to_string(::getpid())) + ".mps");
  std::ofstream(path) << s;
  const MipResult g = glpk_solve_mip(m, {});
  ASSERT_EQ(g.status, MipStatus::optimal);
  EXPECT_NEAR(glpk_optimum_of_file(path.string()), g.objective, 1e-9);
  std::filesystem::remove(path);
}

TEST(Mps, UnwritablePathOrUnsupportedProblemIsAnInputError) {
  const Problem p = testing::random_gap(1, {});
  EXPECT_THROW(write_model_mps(p, "/nonexistent-dir/x.mps"), InputError);
  EXPECT_THROW(write_model_mps(p, "/tmp/never-written.mps", "big-M"), InputError);  // names are lower case
  Problem two = p;  // robots that differ: the gap MIP models identical ones only
  two.robots.push_back(two.robots[0]);
  two.robots.back().name = "other";
  two.robots.back().t_end -= 1.0;
  EXPECT_THROW(write_model_mps(two, "/tmp/never-written.mps"), InputError);
}

// `exsched solve INSTANCE --write-model F.mps`: the CLI writes the model of
// the instance (request model when it has requests) and still solves; an
// unwritable path is a one-line error with exit 2 and leaves no file.
TEST(Mps, CliWritesTheModelOrFailsInOneLine) {
  const auto dir = std::filesystem::temp_directory_path() / (std::string("exsched_cli_mps_").append(std::to_string(::getpid())));
  std::filesystem::create_directories(dir);
  const std::string fig3 = exsched::testing::source_path("problems/examples/paper-figure3.json").string();
  const std::string mps = (dir / "fig3.mps").string(), err = (dir / "err.txt").string();
  const std::string cli = "'" + exsched::testing::cli_path() + "' solve '" + fig3 + "' --backend mip";
  int st = std::system((cli + " --write-model '" + mps + "' >/dev/null 2>'" + err + "'").c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 0);
  ASSERT_TRUE(std::filesystem::exists(mps));
  EXPECT_FALSE(std::filesystem::exists(mps + ".tmp"));
  std::ifstream e1(err);
  std::string line;
  std::getline(e1, line);
  EXPECT_NE(line.find("gap orienteering model (time-flow) written to"), std::string::npos)
      << "auto: the time-flow model cbc and glpk solve; " << line;
  // --opt formulation=big-m writes the big-M model the backends solve with it.
  st = std::system((cli + " --opt formulation=big-m --write-model '" + mps + "' >/dev/null 2>'" + err + "'").c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  std::ifstream e3(err);
  std::getline(e3, line);
  EXPECT_NE(line.find("gap orienteering model (big-M) written to"), std::string::npos) << line;
  // An office interval has requests: its request model is written.
  const std::string office = (dir / "office.json").string(), office_mps = (dir / "office.mps").string();
  st = std::system(("'" + exsched::testing::cli_path() + "' generate office --seed 1 -o '" + office + "'").c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  st = std::system(("'" + exsched::testing::cli_path() + "' solve '" + office + "' --write-model '" + office_mps +
                    "' >/dev/null 2>'" + err + "'").c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  std::ifstream e0(err);
  std::getline(e0, line);
  EXPECT_NE(line.find("request-scheduling model written to"), std::string::npos) << line;
  EXPECT_TRUE(std::filesystem::exists(office_mps));
  glp_term_out(GLP_OFF);
  glp_prob* g = glp_create_prob();
  EXPECT_EQ(glp_read_mps(g, GLP_MPS_FILE, nullptr, mps.c_str()), 0);
  EXPECT_GT(glp_get_num_cols(g), 0);
  glp_delete_prob(g);
  const std::string bad = (dir / "no-such-dir" / "x.mps").string();
  st = std::system((cli + " --write-model '" + bad + "' >/dev/null 2>'" + err + "'").c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 2);
  std::ifstream e2(err);
  std::stringstream ss;
  ss << e2.rdbuf();
  EXPECT_EQ(ss.str(), "exsched: --write-model " + bad + ": cannot open for writing\n");
  EXPECT_FALSE(std::filesystem::exists(bad));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace exsched::mip
