// hoverlab sweep under `mpirun -np 2`: the ranks split the cells and rank 0 writes a map.csv equal
// byte for byte to one process's. CI runs the tests as root in a container, which OpenMPI refuses
// without --allow-run-as-root and whose core count may be below the ranks (--oversubscribe).
// A `timeout` in front turns a rank left waiting into a failure instead of a stuck test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/run_hoverlab.h"
#include "tests/support/temp_dir.h"

namespace hoverlab {
namespace {

using testing::TempDir;

const std::string kScenario = HOVERLAB_DATA_DIR "/scenarios/case1.json";

// Under AddressSanitizer, OpenMPI's leaks at init are suppressed by library in .ci/lsan.supp; the
// leaking frames sit in plugins that are unloaded before the report and have no frame pointers, so
// only the slow unwinder reaches the libmpi frames that the suppressions name. Ignored otherwise.
testing::CommandResult RunUnderMpirun(int ranks, const std::string& args) {
  return testing::RunCommand("ASAN_OPTIONS=\"${ASAN_OPTIONS}:fast_unwind_on_malloc=0\" timeout 300 " HOVERLAB_MPIEXEC
                             " --allow-run-as-root --oversubscribe -np " +
                             std::to_string(ranks) + " " HOVERLAB_EXE " " + args);
}

int Count(const std::string& text, const std::string& word) {
  int n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(SweepMpiTest, TwoRanksWriteTheMapOfOneProcessByteForByte) {
  TempDir dir;
  const std::string sweep = "sweep --scenario " + kScenario + " --vary gains --n 8 --out ";
  const auto [status, output] = testing::RunHoverlab(sweep + dir.File("one"));
  ASSERT_EQ(status, 0) << output;
  EXPECT_EQ(output.find("rank"), std::string::npos) << output;  // no launcher: one process, no MPI

  const auto [mpi_status, mpi_output] = RunUnderMpirun(2, sweep + dir.File("two"));
  ASSERT_EQ(mpi_status, 0) << mpi_output;
  EXPECT_EQ(Count(mpi_output, "wrote "), 1) << mpi_output;                                   // rank 0 alone reports
  EXPECT_NE(mpi_output.find("rank 0's share of 2 ranks"), std::string::npos) << mpi_output;  // and draws
  const std::string csv = testing::ReadText(dir.File("one/map.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 65);  // header and 8 x 8 cells
  EXPECT_EQ(testing::ReadText(dir.File("two/map.csv")), csv);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.File("two")), {}), 3);  // no temporaries
  EXPECT_EQ(nlohmann::json::parse(testing::ReadText(dir.File("two/map.json")))["processes"].get<int>(), 2);
  EXPECT_GT(std::filesystem::file_size(dir.File("two/map.png")), 10000u);
}

TEST(SweepMpiTest, BadInputEndsEveryRankWith2AndWritesNothing) {
  TempDir dir;
  const std::string out = dir.File("out");
  const auto [status, output] = RunUnderMpirun(2, "sweep --scenario " + kScenario + " --vary speeds --out " + out);
  EXPECT_EQ(status, 2) << output;
  // Each rank checks the input before MPI starts and says why it stops; mpirun ends the job at the
  // first rank that exits non-zero, so the second may not have printed yet.
  EXPECT_GE(Count(output, "--vary: expected gains or latencies"), 1) << output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace hoverlab
