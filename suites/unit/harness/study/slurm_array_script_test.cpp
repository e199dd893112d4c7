// The batch scripts of `ttdyn sweep submit --slurm` (tools/harness/study/slurm_array_script.hpp):
// their text, and that what comes from the user (the out folder, the overrides) reaches the
// command unchanged through /bin/sh (checked by running the script's command line with sh) and
// cannot break an #SBATCH line. That sbatch itself reads the #SBATCH lines as meant is checked by
// the cluster test (suites/cli/cluster/slurm_array.sh), on a real slurm.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "suites/support/scratch_folder.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/study/slurm_array_script.hpp"

namespace ttdyn::test::slurm_script_test {

namespace fs = std::filesystem;
using ttdyn::harness::InputError;
using ttdyn::harness::Override;
using namespace ttdyn::harness::study;

namespace {

SlurmSweepJob quarter_car_job() {
  SlurmSweepJob j;
  j.program = "/opt/ttdyn/bin/ttdyn";
  j.case_path = "/src/suites/cli/sweep/quarter-car-sweep.toml";
  j.out_root = "/scratch/sweeps";
  j.case_id = "quarter-car-sweep";
  j.points = 4;
  j.log_folder = "/scratch/sweeps/quarter-car-sweep/slurm";
  return j;
}

// Runs `sh script` with SLURM_ARRAY_TASK_ID set and the program replaced by one that prints each
// argument on a line of its own in brackets; returns what it printed.
std::string arguments_seen_by_the_program(SlurmSweepJob j, const std::string& which) {
  const fs::path dir = ttdyn::test::empty_scratch_folder(which);
  const fs::path program = dir / "print-arguments";
  {
    std::ofstream(program) << "#!/bin/sh\nfor a; do printf '[%s]\\n' \"$a\"; done\n";
  }
  fs::permissions(program, fs::perms::owner_all);
  j.program = program.string();
  const fs::path script = dir / (which + ".sbatch");
  std::ofstream(script) << (which == "array" ? slurm_array_script(j) : slurm_merge_script(j));
  const std::string cmd = "cd '" + dir.string() + "' && SLURM_ARRAY_TASK_ID=2 sh " + which +
                          ".sbatch > seen.txt 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir / "seen.txt");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(SlurmArrayScript, OneTaskPerPointEachRunningItsPoint) {
  SlurmSweepJob j = quarter_car_job();
  j.partition = "test";
  j.time = "10:00";
  EXPECT_EQ(slurm_array_script(j),
            "#!/bin/sh\n"
            "# Sweep quarter-car-sweep: one task of this job array per point (4), each `ttdyn sweep point`\n"
            "# into the point's folder; the merge job (merge.sbatch) then writes sweep.csv.\n"
            "#SBATCH --job-name=\"ttdyn-sweep-quarter-car-sweep\"\n"
            "#SBATCH --output=\"/scratch/sweeps/quarter-car-sweep/slurm/point-%A_%a.log\"\n"
            "#SBATCH --ntasks=1\n"
            "#SBATCH --partition=\"test\"\n"
            "#SBATCH --time=\"10:00\"\n"
            "#SBATCH --array=0-3\n"
            "exec '/opt/ttdyn/bin/ttdyn' sweep point '/src/suites/cli/sweep/quarter-car-sweep.toml' "
            "--index \"${SLURM_ARRAY_TASK_ID:?not set: submit this script with sbatch}\" "
            "--out '/scratch/sweeps'\n");
}

TEST(SlurmArrayScript, TheMergeRunsTheSweepAndDiesWithAFailedPoint) {
  EXPECT_EQ(slurm_merge_script(quarter_car_job()),
            "#!/bin/sh\n"
            "# Sweep quarter-car-sweep: after every task of the array (submitted with "
            "--dependency=afterok:<array job>),\n"
            "# `ttdyn sweep run` finds the 4 points current and writes sweep.csv.\n"
            "#SBATCH --job-name=\"ttdyn-merge-quarter-car-sweep\"\n"
            "#SBATCH --output=\"/scratch/sweeps/quarter-car-sweep/slurm/merge-%j.log\"\n"
            "#SBATCH --ntasks=1\n"
            "#SBATCH --kill-on-invalid-dep=yes\n"
            "exec '/opt/ttdyn/bin/ttdyn' sweep run '/src/suites/cli/sweep/quarter-car-sweep.toml' "
            "--jobs 1 --out '/scratch/sweeps'\n");
}

TEST(SlurmArrayScript, OverridesAndPathsReachTheProgramUnchanged) {
  SlurmSweepJob j = quarter_car_job();
  j.out_root = "/scratch/it's a \"sweep\" #1 $(touch pwned) `touch pwned` %d";
  j.case_path = "/src/case's dir/c.toml";
  j.overrides = {{Override::Kind::set, "case.description", "it's \"quoted\" $HOME\nline two"},
                 {Override::Kind::scale, "run.duration", "0.5"}};
  const std::string expected_tail = "[" + j.case_path + "]\n";
  const std::string rest = "[--out]\n[" + j.out_root +
                           "]\n[--set]\n[case.description=it's \"quoted\" $HOME\nline two]\n"
                           "[--scale]\n[run.duration=0.5]\n";
  EXPECT_EQ(arguments_seen_by_the_program(j, "array"),
            "[sweep]\n[point]\n" + expected_tail + "[--index]\n[2]\n" + rest);
  EXPECT_EQ(arguments_seen_by_the_program(j, "merge"),
            "[sweep]\n[run]\n" + expected_tail + "[--jobs]\n[1]\n" + rest);
  EXPECT_FALSE(fs::exists(ttdyn::test::scratch_folder("array") / "pwned"));
}

TEST(SlurmArrayScript, TheLogPathIsQuotedForSbatchAndSlurmsFileNamePattern) {
  SlurmSweepJob j = quarter_car_job();
  j.log_folder = "/scratch/it's a \"sweep\" #1 %d\\x";
  EXPECT_THROW(slurm_array_script(j), InputError);  // no file name pattern holds a backslash
  j.log_folder = "/scratch/it's a \"sweep\" #1 %d";
  const std::string s = slurm_array_script(j);
  EXPECT_NE(s.find("#SBATCH --output=\"/scratch/it's a \\\"sweep\\\" #1 %%d/point-%A_%a.log\"\n"),
            std::string::npos)
      << s;
}

TEST(SlurmArrayScript, SbatchQuotingEscapesQuoteAndBackslashAndRefusesControlCharacters) {
  EXPECT_EQ(sbatch_quoted("a b#c", "x"), "\"a b#c\"");
  EXPECT_EQ(sbatch_quoted("say \"hi\" \\ 'there'", "x"), "\"say \\\"hi\\\" \\\\ 'there'\"");
  EXPECT_THROW(sbatch_quoted("line\n#SBATCH --x", "--out"), InputError);
  EXPECT_EQ(slurm_literal_filename("/a/100%/b", "--out"), "/a/100%%/b");
}

TEST(SlurmArrayScript, BadOptionsAreRefusedNamingTheOption) {
  const auto message_of = [](const SlurmSweepJob& j) {
    try {
      (void)slurm_array_script(j);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SlurmSweepJob j = quarter_car_job();
  j.partition = "test\n#SBATCH --uid=0";
  EXPECT_NE(message_of(j).find("--partition"), std::string::npos) << message_of(j);
  j.partition = "test,debug";
  EXPECT_EQ(message_of(j), "no error");
  for (const std::string t : {"10", "10:30", "1:00:00", "2-12", "2-12:30", "2-12:30:15",
                              "UNLIMITED", "infinite"}) {
    j.time = t;
    EXPECT_EQ(message_of(j), "no error") << t;
  }
  for (const std::string t : {"ten", "1:2:3:4", "-5", "10 --uid=0", "1-"}) {
    j.time = t;
    EXPECT_NE(message_of(j).find("--time"), std::string::npos) << t << ": " << message_of(j);
  }
  j.time = "";
  j.log_folder = "/scratch/new\nline";
  EXPECT_NE(message_of(j).find("--out"), std::string::npos) << message_of(j);
}

}  // namespace ttdyn::test::slurm_script_test
