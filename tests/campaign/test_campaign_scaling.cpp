// Campaigns beyond one process, through the executable: over MPI ranks (mpirun), and in slices
// for a batch scheduler (--points, merge, the Slurm scripts). Every way of running a campaign
// must give the threaded run's design and bit-identical responses.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "campaign/tiny_campaign.hpp"
#include "support/executable.hpp"

namespace {

namespace fs = std::filesystem;
using dmls::testing::column;
using dmls::testing::csv;
using dmls::testing::Outcome;
using dmls::testing::run_command;
using dmls::testing::run_dmls;
using dmls::testing::tiny_campaign;

/// A bed per point: the restitution of the powder is a mechanical property, so it changes the bed.
const std::string kRestitutionLevels = R"(
[[design.factor]]
key = "material.restitution"
min = 0.6
max = 0.8
)";

/// results.csv without its wall-clock column, the only one allowed to differ between runs.
std::vector<std::vector<std::string>> results_without_wall_time(const fs::path& store) {
  auto rows = csv(store / "results.csv");
  const std::size_t wall = column(rows.at(0), "wall_time");
  for (auto& row : rows) {
    if (wall < row.size()) row.erase(row.begin() + static_cast<std::ptrdiff_t>(wall));
  }
  return rows;
}

class CampaignScaling : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / (std::string("dmls_scaling_") + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(folder_ / name) << text;
    return folder_ / name;
  }
  /// The campaign run as today, on one process with two threads.
  fs::path threaded_run(const fs::path& file) const {
    const fs::path store = folder_ / "threaded";
    const Outcome run = run_dmls("--threads 2 " + file.string() + " -o " + store.string(), folder_);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return store;
  }

  fs::path folder_;
};

#if DMLS_WITH_MPI
constexpr bool kWithMpi = true;
constexpr const char* kMpiexec = DMLS_MPIEXEC;
#else
constexpr bool kWithMpi = false;
constexpr const char* kMpiexec = "";
#endif

/// mpirun with what CI needs: more ranks than cores, and root (CI runs as root). Under
/// AddressSanitizer the ranks run without leak detection: OpenMPI's own allocations in MPI_Init
/// (its plugins are unloaded before the report, so they cannot be suppressed by name) would be
/// reported as leaks; our code's leaks are checked by the threaded runs of the same campaigns.
std::string mpirun(int ranks) {
  const char* sanitizer = std::getenv("ASAN_OPTIONS");
  const std::string environment =
      sanitizer == nullptr ? "" : " -x ASAN_OPTIONS=" + std::string(sanitizer) + ":detect_leaks=0";
  return std::string(kMpiexec) + " --oversubscribe" +
         (geteuid() == 0 ? " --allow-run-as-root" : "") + environment + " -np " +
         std::to_string(ranks) + " ";
}

/// The campaign `file` on three MPI ranks (two workers), one thread each, into `store`.
Outcome run_on_three_ranks(const fs::path& file, const fs::path& store) {
  return run_command(
      mpirun(3) + DMLS_EXECUTABLE + " --threads 1 " + file.string() + " -o " + store.string(),
      store.parent_path());
}

TEST_F(CampaignScaling, MpiRanksGiveTheThreadedRunsDesignAndResponses) {
  if (!kWithMpi) GTEST_SKIP() << "built without MPI";
  const fs::path file = write("tiny.toml", tiny_campaign(4, kRestitutionLevels));
  const fs::path threaded = threaded_run(file);
  const fs::path store = folder_ / "mpi";
  const Outcome run = run_on_three_ranks(file, store);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("on 2 worker rank(s)"), std::string::npos) << run.err;
  EXPECT_EQ(dmls::testing::slurp(store / "design.csv"),
            dmls::testing::slurp(threaded / "design.csv"));
  EXPECT_EQ(results_without_wall_time(store), results_without_wall_time(threaded));
  std::size_t beds = 0;
  for (const auto& entry : fs::directory_iterator(store / "beds")) {
    beds += fs::exists(entry.path() / "bed.h5") && fs::exists(entry.path() / "position.json");
  }
  EXPECT_EQ(beds, 4u);
  EXPECT_TRUE(fs::exists(store / "points" / "000004" / "timeseries.csv"))
      << "the worker's files reach the store";
}

TEST_F(CampaignScaling, MpiRanksRunReplicatesAsTheThreadedRunDoes) {
  if (!kWithMpi) GTEST_SKIP() << "built without MPI";
  std::string text = tiny_campaign(3);
  text.replace(text.find("seed = 3\n"), 9, "seed = 3\nreplicates = 2\n");
  const fs::path file = write("tiny.toml", text);
  const fs::path threaded = threaded_run(file);
  const fs::path store = folder_ / "mpi";
  const Outcome run = run_on_three_ranks(file, store);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(results_without_wall_time(store), results_without_wall_time(threaded));
  EXPECT_TRUE(fs::exists(store / "points" / "000003-r2" / "timeseries.csv"))
      << "a replicate's files reach the store";
}

/// A process's state letter and parent, from /proc (state 0 when the process is gone).
struct ProcessState {
  char state = 0;
  pid_t parent = -1;
};

ProcessState state_of(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  const std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  ProcessState result;
  if (close == std::string::npos) return result;
  std::istringstream rest(text.substr(close + 2));
  rest >> result.state >> result.parent;
  return result;
}

/// The value of `variable` in the environment of process `pid`, empty when it has none.
std::string environment_of(pid_t pid, const std::string& variable) {
  std::ifstream environ("/proc/" + std::to_string(pid) + "/environ");
  for (std::string entry; std::getline(environ, entry, '\0');) {
    if (entry.rfind(variable + "=", 0) == 0) return entry.substr(variable.size() + 1);
  }
  return "";
}

/// The pid of a live job process of a worker rank of `launcher` (mpirun): a child, not a
/// zombie, of a child of it whose rank is not 0. Rank 0 runs no jobs; whatever it starts (or a
/// job that has just finished) would die or be gone without a job to re-queue.
pid_t job_process_of(pid_t launcher) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = std::stoi(name);
    const ProcessState job = state_of(pid);
    if (job.parent <= 0 || job.state == 0 || job.state == 'Z') continue;
    if (state_of(job.parent).parent != launcher) continue;
    const std::string rank = environment_of(job.parent, "OMPI_COMM_WORLD_RANK");
    if (!rank.empty() && rank != "0") return pid;
  }
  return -1;
}

/// Starts `command` in a process group of its own; returns its pid.
pid_t launch(const std::string& command) {
  const pid_t launcher = fork();
  if (launcher == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return launcher;
}

/// The first job process to appear under `launcher` within two minutes, or -1.
pid_t first_job_process(pid_t launcher) {
  pid_t job = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (job < 0 && std::chrono::steady_clock::now() < deadline) {
    job = job_process_of(launcher);
    if (job < 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return job;
}

/// Every point of results.csv in `store` is done.
void expect_every_point_done(const fs::path& store, std::size_t points) {
  const auto results = csv(store / "results.csv");
  ASSERT_EQ(results.size(), points + 1);
  for (std::size_t i = 1; i < results.size(); ++i) {
    EXPECT_EQ(results[i][column(results[0], "status")], "done") << i;
  }
}

TEST_F(CampaignScaling, AKilledWorkerRankIsGivenUpAndTheCampaignFinishes) {
  if (!kWithMpi) GTEST_SKIP() << "built without MPI";
  const fs::path file = write("tiny.toml", tiny_campaign(4, "", "20 ms"));
  const fs::path store = folder_ / "mpi";
  const pid_t launcher =
      launch(mpirun(3) + "--enable-recovery " + DMLS_EXECUTABLE + " --threads 1 --rank-timeout 3 " +
             file.string() + " -o " + store.string() + " 2>" + (folder_ / "err.txt").string());
  ASSERT_GT(launcher, 0);
  // The rank running the first job (the bed's), not the job's process: the rank itself dies.
  const pid_t job = first_job_process(launcher);
  ASSERT_GT(job, 0) << "no job process appeared";
  const pid_t rank = state_of(job).parent;
  ASSERT_NE(environment_of(rank, "OMPI_COMM_WORLD_RANK"), "0") << "rank 0 is not a worker";
  kill(rank, SIGKILL);
  int status = 0;
  waitpid(launcher, &status, 0);
  const std::string err = dmls::testing::slurp(folder_ / "err.txt");
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 0) << err;
  EXPECT_NE(err.find("sent nothing for 3 s while running a job: given up"), std::string::npos)
      << err;
  EXPECT_NE(err.find("its rank fell silent; re-queued"), std::string::npos) << err;
  expect_every_point_done(store, 4);
  // The job process of the killed rank died with it (gone, or a zombie nobody has reaped yet).
  const char job_state = state_of(job).state;
  EXPECT_TRUE(job_state == 0 || job_state == 'Z') << job_state;
}

TEST_F(CampaignScaling, MpiRanksFailTheRunsOfABedThatCannotBeMade) {
  if (!kWithMpi) GTEST_SKIP() << "built without MPI";
  const fs::path file = write("tiny.toml", dmls::testing::without_a_bed(tiny_campaign(4)));
  const Outcome run = run_on_three_ranks(file, folder_ / "mpi");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("could not be made: layer 1 recoat: the blade swept every particle off "
                         "the bed"),
            std::string::npos)
      << run.err;
  const auto results = csv(folder_ / "mpi" / "results.csv");
  ASSERT_EQ(results.size(), 5u);
  for (std::size_t i = 1; i < results.size(); ++i) {
    EXPECT_EQ(results[i][column(results[0], "status")], "failed") << i;
  }
}

TEST_F(CampaignScaling, AStopSignalToMpirunKeepsTheFinishedRecordsAndTheRunResumes) {
  if (!kWithMpi) GTEST_SKIP() << "built without MPI";
  // Points of a second or so each (a second layer's deposit and recoat), so that the signal
  // comes while some run.
  std::string text = tiny_campaign(8, "", "20 ms");
  text.insert(text.find("layer_thickness"), "layers = 2\n");
  const fs::path file = write("tiny.toml", text);
  const fs::path store = folder_ / "mpi";
  const pid_t launcher = launch(mpirun(3) + DMLS_EXECUTABLE + " --threads 1 " + file.string() +
                                " -o " + store.string() + " 2>" + (folder_ / "err.txt").string());
  ASSERT_GT(launcher, 0);
  // SIGTERM to mpirun (what a scheduler sends) once the first point's record is written.
  const auto records = [&] {
    int n = 0;
    if (!fs::exists(store / "points")) return n;
    for (const auto& point : fs::directory_iterator(store / "points")) {
      n += fs::exists(point.path() / "result.json");
    }
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (records() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(records(), 0) << dmls::testing::slurp(folder_ / "err.txt");
  kill(launcher, SIGTERM);
  int status = 0;
  waitpid(launcher, &status, 0);
  const std::string err = dmls::testing::slurp(folder_ / "err.txt");
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << err;
  // Said on the terminal when mpirun still forwards the dying rank's output, and always in the
  // store's log.
  const std::string said = "interrupted: the MPI job ends; the finished simulations are kept in " +
                           store.string() + "; run the same command to resume";
  EXPECT_NE(dmls::testing::slurp(store / "campaign.log").find(said), std::string::npos) << err;
  const int kept = records();
  ASSERT_LT(kept, 8) << "stopped before the end";
  // The same command again: the kept records are whole and reused, the rest run.
  const Outcome resumed = run_on_three_ranks(file, store);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  // Nothing kept is lost (a record being renamed into place as the ranks died may be kept too).
  const std::string before = " finished before, ";
  const std::size_t at = resumed.err.find(before);
  ASSERT_NE(at, std::string::npos) << resumed.err;
  const std::size_t number = resumed.err.rfind(", ", at) + 2;
  EXPECT_GE(std::stoi(resumed.err.substr(number, at - number)), kept) << resumed.err;
  expect_every_point_done(store, 8);
}

TEST_F(CampaignScaling, AKilledJobProcessIsRunAgainAndTheCampaignFinishes) {
  if (!kWithMpi) GTEST_SKIP() << "built without MPI";
  const fs::path file = write("tiny.toml", tiny_campaign(4, "", "20 ms"));
  const fs::path store = folder_ / "mpi";
  const pid_t launcher = launch(mpirun(3) + DMLS_EXECUTABLE + " --threads 1 " + file.string() +
                                " -o " + store.string() + " 2>" + (folder_ / "err.txt").string());
  ASSERT_GT(launcher, 0);
  // Kill the first job process to appear (a bed or a point, on either worker) once; one that
  // ends between being found and the signal (kill fails) makes way for the next.
  pid_t victim = -1;
  for (int tries = 0; tries < 100 && victim < 0; ++tries) {
    victim = first_job_process(launcher);
    ASSERT_GT(victim, 0) << "no job process appeared";
    if (kill(victim, SIGKILL) != 0) victim = -1;
  }
  ASSERT_GT(victim, 0) << "no job process lived long enough to be killed";
  int status = 0;
  waitpid(launcher, &status, 0);
  const std::string err = dmls::testing::slurp(folder_ / "err.txt");
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 0) << err;
  EXPECT_NE(err.find("killed by signal 9"), std::string::npos) << err;
  EXPECT_NE(err.find("re-queued"), std::string::npos) << err;
  expect_every_point_done(store, 4);
}

TEST_F(CampaignScaling, SlurmSlicesAndTheirMergeGiveTheWholeRun) {
  const fs::path file = write("tiny.toml", tiny_campaign(4, kRestitutionLevels));
  const fs::path threaded = threaded_run(file);
  const fs::path store = folder_ / "sliced";
  const Outcome scripts = run_dmls(
      "--threads 1 slurm " + file.string() + " -o " + store.string() + " --points-per-task 3",
      folder_);
  ASSERT_EQ(scripts.exit_code, 0) << scripts.err;
  const std::string array = dmls::testing::slurp(store / "slurm" / "points.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=0-1\n"), std::string::npos) << array;
  // The scripts run as Slurm would run them: each array task, then the merge job.
  for (int task = 0; task < 2; ++task) {
    const Outcome slice =
        run_command("SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " SLURM_CPUS_PER_TASK=1 bash " +
                        (store / "slurm" / "points.sbatch").string(),
                    folder_);
    ASSERT_EQ(slice.exit_code, 0) << slice.err;
  }
  EXPECT_TRUE(fs::exists(store / "partials" / "4-4" / "points" / "000004" / "result.json"));
  EXPECT_FALSE(fs::exists(store / "results.csv")) << "slices write their own partial stores";
  const Outcome merged = run_command(
      "SLURM_CPUS_PER_TASK=1 bash " + (store / "slurm" / "merge.sbatch").string(), folder_);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.err.find("4 point(s) copied"), std::string::npos) << merged.err;
  EXPECT_NE(merged.err.find("4 finished before, 0 to run"), std::string::npos) << merged.err;
  EXPECT_EQ(results_without_wall_time(store), results_without_wall_time(threaded));
  EXPECT_EQ(dmls::testing::slurp(store / "design.csv"),
            dmls::testing::slurp(threaded / "design.csv"));

  // Merging again changes nothing.
  const Outcome again = run_dmls("merge " + store.string(), folder_);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("0 point(s) copied, 4 already there"), std::string::npos) << again.err;
  EXPECT_EQ(results_without_wall_time(store), results_without_wall_time(threaded));
}

TEST_F(CampaignScaling, BadSlicesAndForeignStoresAreRefused) {
  const fs::path file = write("tiny.toml", tiny_campaign(2));
  const fs::path store = folder_ / "store";
  for (const char* slice : {"0-1", "2-1", "1-3", "a-b", "1,"}) {
    const Outcome bad =
        run_dmls(file.string() + " -o " + store.string() + " --points " + slice, folder_);
    EXPECT_EQ(bad.exit_code, 2) << slice << ": " << bad.err;
    EXPECT_NE(bad.err.find("--points " + std::string(slice)), std::string::npos) << bad.err;
  }
  ASSERT_EQ(
      run_dmls("--threads 2 " + file.string() + " -o " + store.string() + " --points 1-2", folder_)
          .exit_code,
      0);
  std::string other = tiny_campaign(2);
  other.replace(other.find("name = \"tiny\""), 13, "name = \"other\"");
  const fs::path foreign = folder_ / "foreign";
  ASSERT_EQ(run_dmls("--threads 2 " + write("other.toml", other).string() + " -o " +
                         foreign.string() + " --points 1",
                     folder_)
                .exit_code,
            0);
  const Outcome refused =
      run_dmls("merge " + store.string() + " " + (store / "partials" / "1-2").string() + " " +
                   (foreign / "partials" / "1").string(),
               folder_);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("holds the campaign 'other', not 'tiny'"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(store / "points" / "000001")) << "nothing is copied from a refused merge";
  EXPECT_EQ(run_dmls("merge " + (folder_ / "nothing").string(), folder_).exit_code, 2);
}

}  // namespace
