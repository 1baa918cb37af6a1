// experiments/suite.py trains variants (preset files) and judges them beside the PD on a suite's
// world sets under its conditions, printing one markdown table per condition (tiny settings: the
// figures are not checked). With --pictures it draws the worst start of each world set's tables
// beside the PD, chosen from the evaluation logs (crafted here to test the choice).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scratch_dir.hpp"

namespace
{
class Suite : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int run(const std::string& args)
  {
    return shell("/usr/bin/python3 " + std::string(WALLFOLLOW_EXPERIMENTS_DIR) + "/suite.py --bin-dir " + BIN_DIR +
                 " " + args + " > " + (dir_ / "out.txt").string() + " 2> " + (dir_ / "err.txt").string());
  }
  std::string writeSuite(const std::string& text)
  {
    const std::string path = (dir_ / "suite.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  // A 4 m square room with two starts 0.5 m from a wall on their right.
  std::string writeRoom(const std::string& name)
  {
    const std::string path = (dir_ / (name + ".yaml")).string();
    std::ofstream(path) << "name: " << name
                        << "\nwalls:\n"
                           "  - {name: s, segment: [-2, -2, 2, -2], thickness: 0.1}\n"
                           "  - {name: e, segment: [2, -2, 2, 2], thickness: 0.1}\n"
                           "  - {name: n, segment: [2, 2, -2, 2], thickness: 0.1}\n"
                           "  - {name: w, segment: [-2, 2, -2, -2], thickness: 0.1}\n"
                           "starts:\n"
                           "  - {name: s1, pose: [0.0, -1.5, 0.0]}\n"
                           "  - {name: s2, pose: [1.5, 0.0, 1.5708]}\n";
    return path;
  }
  // An evaluation log as train_fast --eval writes it for a set of two worlds: per world its name,
  // then a line per start (`crash` at that time, else the whole 20 s), then the summary.
  struct StartLine
  {
    std::string start;
    double crash;  // s, 0: no crash
    double band;   // %
  };
  static std::string crafted(const std::vector<StartLine>& a, const std::vector<StartLine>& b)
  {
    std::string text = "train_fast (crafted)\n";
    char line[200];
    for (const auto& [name, starts] : { std::make_pair("a", a), std::make_pair("b", b) })
    {
      text += std::string("world ") + name + "\n";
      for (const StartLine& s : starts)
      {
        std::snprintf(line, sizeof(line),
                      "  greedy from %-12s %6.1f s  %-10s  %5.1f m  laps 0  band %5.1f %%  mean|d-dw| 0.040 m  first lap -\n",
                      s.start.c_str(), s.crash > 0 ? s.crash : 20.0, s.crash > 0 ? "collision" : "time_limit", 4.0,
                      s.band);
        text += line;
      }
    }
    return text + "greedy summary: controller table  worlds 2  starts 4  crash-free 50.0 %  band 50.0 %  "
                  "mean|d-dw| 0.040 m  laps 0\n";
  }
  // Each seed's log of the world set `pair` under 10hz, where suite.py keeps it.
  void writeLogs(const std::vector<std::string>& logs)
  {
    for (std::size_t i = 0; i < logs.size(); ++i)
      writeFile(dir_ / "out" / "eval" / ("default_seed_" + std::to_string(i + 1)) / "pair__10hz.txt", logs[i]);
  }
  // The `worst` entry of results.json's first row: "WORLD_FILE START SEED LOGGED_SECONDS LOGGED_BAND".
  std::string worstInResults()
  {
    const std::string out = (dir_ / "worst.txt").string();
    shell("/usr/bin/python3 -c \"import json, os; w = json.load(open('" + (dir_ / "out" / "results.json").string() +
          "'))[0]['variants']['default']['worst']; print(os.path.basename(w['world']), w['start'], w['seed'], "
          "w['log']['seconds'], w['log']['band'])\" > " + out + " 2>&1");
    return readFile(out);
  }
};

TEST_F(Suite, PrintsThePdAndEachVariantPerWorldSetAndCondition)
{
  const std::string suite = writeSuite(
      "seconds: 5\nworld_sets:\n  u_turn: u_turn\n  rooms: gen:2000\nconditions:\n  10hz: []\n  5hz: [--scan-rate, '5']\n");
  ASSERT_EQ(run("--suite " + suite + " --out " + (dir_ / "out").string() + " --variants default --seeds 1 --episodes 2"),
            0)
      << readFile(dir_ / "err.txt");
  const std::string table = readFile(dir_ / "out.txt");
  for (const char* text : { "### 10hz", "### 5hz", "| u_turn |", "| rooms |", "default (1 seeds): crash-free" })
  {
    EXPECT_NE(table.find(text), std::string::npos) << text << "\n" << table;
  }
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "results.json"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "default" / "seed_1" / "q_table.yaml"));
  EXPECT_EQ(table.find("PD on the actions"), std::string::npos) << table;
}

TEST_F(Suite, PdActionsAddsThePdOnTheTablesActionsBesideThePd)
{
  const std::string suite = writeSuite("seconds: 5\nworld_sets:\n  u_turn: u_turn\nconditions:\n  10hz: []\n");
  ASSERT_EQ(run("--suite " + suite + " --out " + (dir_ / "out").string() +
                " --variants default --seeds 1 --episodes 2 --pd-actions"),
            0)
      << readFile(dir_ / "err.txt");
  const std::string table = readFile(dir_ / "out.txt");
  EXPECT_NE(table.find("PD on the actions: crash-free"), std::string::npos) << table;
  EXPECT_NE(readFile(dir_ / "out" / "results.json").find("\"pd_actions\": {"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "eval" / "pd_actions"));
}

TEST_F(Suite, TablesJudgesTablesTrainedElsewhereWithoutTrainingThem)
{
  const std::string suite = writeSuite("seconds: 5\nworld_sets:\n  u_turn: u_turn\nconditions:\n  10hz: []\n");
  ASSERT_EQ(run("--suite " + suite + " --out " + (dir_ / "first").string() + " --variants default --seeds 1 --episodes 2"),
            0)
      << readFile(dir_ / "err.txt");
  const std::string trained = (dir_ / "first" / "default").string();
  const std::string out = " --out " + (dir_ / "out").string();
  ASSERT_EQ(run("--suite " + suite + out + " --variants '' --seeds 1 --tables mine=" + trained), 0)
      << readFile(dir_ / "err.txt");
  EXPECT_NE(readFile(dir_ / "out.txt").find("mine (1 seeds): crash-free"), std::string::npos)
      << readFile(dir_ / "out.txt");
  EXPECT_EQ(readFile(dir_ / "err.txt").find("trained"), std::string::npos) << readFile(dir_ / "err.txt");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "mine"));

  EXPECT_EQ(run("--suite " + suite + out + " --seeds 1-2 --tables mine=" + trained), 2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("seed_2/q_table.yaml"), std::string::npos) << readFile(dir_ / "err.txt");
  EXPECT_EQ(run("--suite " + suite + out + " --seeds 1 --tables " + trained), 2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("expected NAME=DIR"), std::string::npos) << readFile(dir_ / "err.txt");
}

static bool isPng(const std::filesystem::path& p)
{
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == "\x89PNG\r\n\x1a\n" && std::filesystem::file_size(p) > 1000;
}

TEST_F(Suite, PicturesDrawTheWorstStartOfTheTablesBesideThePd)
{
  const std::string suite = writeSuite("seconds: 20\nworld_sets:\n  room: " + writeRoom("room") +
                                       "\nconditions:\n  10hz: []\n");
  ASSERT_EQ(run("--suite " + suite + " --out " + (dir_ / "out").string() +
                " --variants default --seeds 1 --episodes 2 --pictures"),
            0)
      << readFile(dir_ / "err.txt");
  const std::filesystem::path png = dir_ / "out" / "pictures" / "10hz" / "room__default.png";
  EXPECT_TRUE(isPng(png));
  const std::string table = readFile(dir_ / "out.txt");
  EXPECT_NE(table.find("### The worst start of each world set"), std::string::npos) << table;
  EXPECT_NE(table.find("- room, 10hz, default: room from s"), std::string::npos) << table;
  EXPECT_NE(table.find(png.string()), std::string::npos) << table;
  EXPECT_EQ(worstInResults().find("room.yaml s"), 0u) << worstInResults();
  EXPECT_NE(readFile(dir_ / "out" / "results.json").find("\"outcome\""), std::string::npos);
  // Both runs of that start are kept beside the picture.
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "pictures" / "10hz" / "room__default.table.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "pictures" / "10hz" / "room__default.pd.csv"));
}

// The worst start over every seed: a crash at 50 s before one at 90 s before none, the lower seed
// on a tie; without a crash the least time in band, then the start's name before the world's place.
TEST_F(Suite, TheWorstStartIsTheEarliestCrashElseTheLeastBand)
{
  const std::string suite = writeSuite("seconds: 20\nworld_sets:\n  pair: " + writeRoom("a") + "," + writeRoom("b") +
                                       "\nconditions:\n  10hz: []\n");
  const std::string args = "--suite " + suite + " --out " + (dir_ / "out").string() + " --variants default --seeds 1-3";
  ASSERT_EQ(run(args + " --episodes 1"), 0) << readFile(dir_ / "err.txt");

  writeLogs({ crafted({ { "s1", 90.0, 80.0 }, { "s2", 0.0, 10.0 } }, { { "s1", 0.0, 70.0 }, { "s2", 0.0, 70.0 } }),
              crafted({ { "s1", 0.0, 70.0 }, { "s2", 0.0, 70.0 } }, { { "s1", 50.0, 90.0 }, { "s2", 0.0, 70.0 } }),
              crafted({ { "s1", 0.0, 70.0 }, { "s2", 50.0, 90.0 } }, { { "s1", 0.0, 70.0 }, { "s2", 0.0, 70.0 } }) });
  ASSERT_EQ(run(args + " --pictures"), 0) << readFile(dir_ / "err.txt");
  EXPECT_EQ(worstInResults(), "b.yaml s1 2 50.0 90.0\n");
  EXPECT_NE(readFile(dir_ / "out.txt").find("- pair, 10hz, default: b from s1, seed 2: "), std::string::npos)
      << readFile(dir_ / "out.txt");
  // The start driven again does not crash at 50 s: the log was crafted, and the suite says so.
  EXPECT_NE(readFile(dir_ / "err.txt").find("a stale log?"), std::string::npos) << readFile(dir_ / "err.txt");

  writeLogs({ crafted({ { "s1", 0.0, 70.0 }, { "s2", 0.0, 55.0 } }, { { "s1", 0.0, 60.0 }, { "s2", 0.0, 65.0 } }),
              crafted({ { "s1", 0.0, 80.0 }, { "s2", 0.0, 40.0 } }, { { "s1", 0.0, 40.0 }, { "s2", 0.0, 75.0 } }),
              crafted({ { "s1", 0.0, 40.5 }, { "s2", 0.0, 41.0 } }, { { "s1", 0.0, 60.0 }, { "s2", 0.0, 60.0 } }) });
  ASSERT_EQ(run(args + " --pictures"), 0) << readFile(dir_ / "err.txt");
  EXPECT_EQ(worstInResults(), "b.yaml s1 2 20.0 40.0\n");
  EXPECT_NE(readFile(dir_ / "out.txt").find("- pair, 10hz, default: b from s1, seed 2: "), std::string::npos)
      << readFile(dir_ / "out.txt");
  EXPECT_TRUE(isPng(dir_ / "out" / "pictures" / "10hz" / "pair__default.png"));
}

TEST_F(Suite, PicturesNeedPerStartLinesAndMatplotlib)
{
  const std::string suite = writeSuite("seconds: 20\nworld_sets:\n  pair: " + writeRoom("a") + "," + writeRoom("b") +
                                       "\nconditions:\n  10hz: []\n");
  const std::string args = "--suite " + suite + " --out " + (dir_ / "out").string() + " --variants default --seeds 1";
  ASSERT_EQ(run(args + " --episodes 1"), 0) << readFile(dir_ / "err.txt");
  const std::string log = (dir_ / "out" / "eval" / "default_seed_1" / "pair__10hz.txt").string();
  writeFile(log, "greedy summary: controller table  worlds 2  starts 4  crash-free 50.0 %  band 50.0 %  "
                 "mean|d-dw| 0.040 m  laps 0\n");
  EXPECT_EQ(run(args + " --pictures"), 1);
  EXPECT_NE(readFile(dir_ / "err.txt").find("no per-start lines in " + log), std::string::npos)
      << readFile(dir_ / "err.txt");
  EXPECT_EQ(readFile(dir_ / "err.txt").find("Traceback"), std::string::npos) << readFile(dir_ / "err.txt");

  // A Python whose matplotlib cannot be imported: refused before anything runs.
  std::filesystem::create_directories(dir_ / "fake" / "matplotlib");
  writeFile(dir_ / "fake" / "matplotlib" / "__init__.py", "raise ImportError('no matplotlib here')\n");
  EXPECT_EQ(shell("PYTHONPATH=" + (dir_ / "fake").string() + " /usr/bin/python3 " +
                  std::string(WALLFOLLOW_EXPERIMENTS_DIR) + "/suite.py --bin-dir " + BIN_DIR + " " + args +
                  " --pictures > " + (dir_ / "out.txt").string() + " 2> " + (dir_ / "err.txt").string()),
            2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("--pictures needs matplotlib"), std::string::npos)
      << readFile(dir_ / "err.txt");
}

TEST_F(Suite, BadUsageIsRejected)
{
  const std::string suite = writeSuite("world_sets:\n  u_turn: u_turn\n");
  EXPECT_EQ(run("--suite " + suite + " --out " + dir_.string() + " --variants nonsense"), 2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("no preset file"), std::string::npos) << readFile(dir_ / "err.txt");
  EXPECT_EQ(run("--suite " + suite + " --out " + dir_.string() + " --seeds a-b"), 2);
  const std::string typo = writeSuite("world_set:\n  u_turn: u_turn\n");
  EXPECT_EQ(run("--suite " + typo + " --out " + dir_.string()), 2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("unknown key(s) world_set"), std::string::npos) << readFile(dir_ / "err.txt");
  EXPECT_EQ(run("--suite " + suite + " --out " + dir_.string() + " --conditions 7hz"), 2);
}

}  // namespace
