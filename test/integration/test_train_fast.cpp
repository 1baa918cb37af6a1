// Runs the in-process trainer as a user does and checks its lap checks: they record one row per
// check, leave the training untouched (same table and episodes.csv bit for bit as without them),
// and reject bad options with a clear message and exit status 2.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scratch_dir.hpp"

namespace
{
namespace fs = std::filesystem;

class TrainFast : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // Exit status of `train_fast <args>`; its stdout and stderr go to dir_/out.txt.
  int run(const std::string& args)
  {
    return shell(std::string(TRAIN_FAST_PATH) + " " + args + " > " + (dir_ / "out.txt").string() + " 2>&1");
  }
};

TEST_F(TrainFast, LapChecksAreRecordedAndLeaveTrainingUntouched)
{
  const fs::path plain = dir_ / "plain";
  const fs::path checked = dir_ / "checked";
  ASSERT_EQ(run("--quiet --world paper --seed 3 --episodes 30 --out " + plain.string()), 0) << readFile(dir_ / "out.txt");
  ASSERT_EQ(run("--quiet --world paper --seed 3 --episodes 30 --lap-check-every 20 --lap-check-seconds 30 --out " +
                checked.string()),
            0)
      << readFile(dir_ / "out.txt");
  EXPECT_NE(readFile(dir_ / "out.txt").find("first clean lap: "), std::string::npos) << readFile(dir_ / "out.txt");
  EXPECT_FALSE(fs::exists(plain / "lap_checks.csv"));
  EXPECT_EQ(readFile(plain / "q_table.yaml"), readFile(checked / "q_table.yaml"));
  EXPECT_EQ(readFile(plain / "episodes.csv"), readFile(checked / "episodes.csv"));

  // A check every 20 episodes and one after the last: episodes 20 and 30, from the first start.
  std::istringstream csv(readFile(checked / "lap_checks.csv"));
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(csv, line))
    rows.push_back(line);
  ASSERT_EQ(rows.size(), 3U) << readFile(checked / "lap_checks.csv");
  EXPECT_EQ(rows[0], "episode,start,laps,end_reason,sim_time");
  EXPECT_EQ(rows[1].rfind("20,south,", 0), 0U) << rows[1];
  EXPECT_EQ(rows[2].rfind("30,south,", 0), 0U) << rows[2];
  for (std::size_t i = 1; i < rows.size(); ++i)
  {
    // Each run ends on a collision or after the 30 s of --lap-check-seconds.
    const bool ok =
        rows[i].find(",collision,") != std::string::npos || rows[i].find(",time_limit,30.0") != std::string::npos;
    EXPECT_TRUE(ok) << rows[i];
  }
}

// --scan-rate sets the control period: one step (a scan and a decision) per 1/rate s of simulated time.
TEST_F(TrainFast, ScanRateSetsTheControlPeriod)
{
  const fs::path out = dir_ / "five_hz";
  ASSERT_EQ(run("--quiet --seed 2 --episodes 4 --scan-rate 5 --out " + out.string()), 0) << readFile(dir_ / "out.txt");
  std::istringstream csv(readFile(out / "episodes.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));  // header: episode,epsilon,steps,sim_time,...
  int rows = 0;
  while (std::getline(csv, line))
  {
    std::istringstream fields(line);
    std::string episode, epsilon, steps, sim_time;
    std::getline(fields, episode, ',');
    std::getline(fields, epsilon, ',');
    std::getline(fields, steps, ',');
    std::getline(fields, sim_time, ',');
    ASSERT_GT(std::stoi(steps), 0) << line;
    EXPECT_NEAR(std::stod(sim_time), 0.2 * std::stoi(steps), 1e-6) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(run("--episodes 5 --scan-rate 0"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--scan-rate must be in (0, 1000] Hz"), std::string::npos)
      << readFile(dir_ / "out.txt");
}

// The starts of --eval drive side by side; the lines, the summary and the trajectory come out the
// same, in the starts' order, for any number of threads (worlds without the start asked for keep
// their header line).
TEST_F(TrainFast, TheEvaluationIsTheSameOnAnyNumberOfThreads)
{
  const std::string eval = "--quiet --episodes 0 --controller hand --eval 20 --eval-world paper,u_turn,straight ";
  std::string first_out, first_trajectory;
  for (const char* threads : { "1", "3" })
  {
    const fs::path trajectory = dir_ / (std::string("t") + threads + ".csv");
    ASSERT_EQ(run(eval + "--threads " + threads + " --trajectory " + trajectory.string()), 0)
        << readFile(dir_ / "out.txt");
    const std::string out = readFile(dir_ / "out.txt");
    EXPECT_NE(out.find("world u_turn\n"), std::string::npos) << out;
    if (first_out.empty())
    {
      first_out = out;
      first_trajectory = readFile(trajectory);
      EXPECT_GT(first_trajectory.size(), 1000u);
      continue;
    }
    EXPECT_EQ(out, first_out);
    EXPECT_EQ(readFile(trajectory), first_trajectory);
  }
  const std::string one = "--quiet --episodes 0 --controller pd --eval 20 --eval-world paper,u_turn --eval-start south ";
  ASSERT_EQ(run(one + "--threads 1"), 0);
  const std::string single = readFile(dir_ / "out.txt");
  EXPECT_NE(single.find("world paper\n  pd from south"), std::string::npos) << single;
  EXPECT_NE(single.find("world u_turn\ngreedy summary"), std::string::npos) << single;
  ASSERT_EQ(run(one + "--threads 2"), 0);
  EXPECT_EQ(readFile(dir_ / "out.txt"), single);
}

TEST_F(TrainFast, ABadThreadCountIsRejected)
{
  EXPECT_EQ(run("--episodes 5 --threads 0"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--threads must be at least 1"), std::string::npos)
      << readFile(dir_ / "out.txt");
}

TEST_F(TrainFast, BadLapCheckOptionsAreRejected)
{
  EXPECT_EQ(run("--episodes 5 --lap-check-every -1"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--lap-check-every must be >= 0"), std::string::npos)
      << readFile(dir_ / "out.txt");
  EXPECT_EQ(run("--world paper --episodes 5 --lap-check-every 2 --lap-check-start nowhere"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("has no start 'nowhere'"), std::string::npos) << readFile(dir_ / "out.txt");
  EXPECT_EQ(run("--world u_turn --episodes 5 --lap-check-every 2"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("has no lap"), std::string::npos) << readFile(dir_ / "out.txt");
  EXPECT_EQ(run("--episodes 5 --lap-check-seconds 0"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--lap-check-seconds must be > 0 s"), std::string::npos)
      << readFile(dir_ / "out.txt");
}

TEST_F(TrainFast, TrainsOnSeveralWorldsInTurnAndEvaluatesOnOthers)
{
  const std::string out = (dir_ / "multi").string();
  ASSERT_EQ(
      run("--quiet --seed 2 --episodes 4 --world straight,u_turn --eval 5 --eval-world inside_corner,i_turn --out " +
          out),
      0)
      << readFile(dir_ / "out.txt");
  const std::string text = readFile(dir_ / "out.txt");
  EXPECT_NE(text.find("on 2 worlds (straight, ...)"), std::string::npos) << text;
  EXPECT_NE(text.find("world inside_corner"), std::string::npos) << text;
  EXPECT_NE(text.find("world i_turn"), std::string::npos) << text;
  EXPECT_NE(text.find("greedy summary: controller table  worlds 2"), std::string::npos) << text;
  // The table records every training world.
  const std::string table = readFile(dir_ / "multi" / "q_table.yaml");
  EXPECT_NE(table.find("straight.yaml,"), std::string::npos);
  EXPECT_NE(table.find("u_turn.yaml"), std::string::npos);
  EXPECT_NE(run("--quiet --episodes 1 --world dir:" + dir_.string() + "/none"), 0);
}

TEST_F(TrainFast, AHeadingStateSpaceTrainsAndIsStoredInTheTable)
{
  const std::string out = (dir_ / "heading").string();
  ASSERT_EQ(run("--quiet --seed 2 --episodes 3 --world straight --set 'state.heading_bounds=[-10,10]' --out " + out), 0)
      << readFile(dir_ / "out.txt");
  const std::string table = readFile(dir_ / "heading" / "q_table.yaml");
  EXPECT_NE(table.find("heading=toward"), std::string::npos);
  EXPECT_NE(table.find("index: 179"), std::string::npos);
  // Driven again from the table alone, the stored state space rules.
  EXPECT_EQ(run("--quiet --episodes 0 --world straight --eval 5 --table " + out + "/q_table.yaml"), 0)
      << readFile(dir_ / "out.txt");
}

TEST_F(TrainFast, EvaluatesThePdBaselineAndTheHandTableOnTheSameStarts)
{
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd --world straight --eval 20"), 0) << readFile(dir_ / "out.txt");
  std::string text = readFile(dir_ / "out.txt");
  EXPECT_NE(text.find("  pd from "), std::string::npos) << text;
  EXPECT_NE(text.find("greedy summary: controller pd  worlds 1"), std::string::npos) << text;
  // The PD follows the straight wall without touching it.
  EXPECT_NE(text.find("crash-free 100.0 %"), std::string::npos) << text;
  ASSERT_EQ(run("--quiet --episodes 0 --controller hand --world straight --eval 20"), 0) << readFile(dir_ / "out.txt");
  text = readFile(dir_ / "out.txt");
  EXPECT_NE(text.find("greedy summary: controller hand"), std::string::npos) << text;
  EXPECT_EQ(run("--quiet --episodes 0 --controller joystick --eval 20"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--controller must be table, pd, pd_actions or hand"), std::string::npos);
  // The PD restricted to the preset's actions sends only their turn rates, at their linear speed.
  const std::string trajectory = (dir_ / "pd_actions.csv").string();
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd_actions --world inside_corner --eval 30 --trajectory " + trajectory), 0)
      << readFile(dir_ / "out.txt");
  EXPECT_NE(readFile(dir_ / "out.txt").find("greedy summary: controller pd_actions  worlds 1"), std::string::npos);
  std::istringstream rows(readFile(trajectory));
  std::string row;
  std::getline(rows, row);  // header: ...,v,w
  std::set<std::string> turns;
  int commands = 0;
  while (std::getline(rows, row))
  {
    const std::size_t w = row.rfind(',');
    const std::size_t v = row.rfind(',', w - 1);
    if (row.substr(v + 1, w - v - 1) == "0.0000")
      continue;  // before the first command
    EXPECT_EQ(row.substr(v + 1, w - v - 1), "0.2000") << row;
    turns.insert(row.substr(w + 1));
    ++commands;
  }
  EXPECT_GT(commands, 150);
  const std::set<std::string> actions = { "1.8200", "0.4000", "0.0000", "-0.4000", "-1.5708" };
  for (const std::string& t : turns)
    EXPECT_EQ(actions.count(t), 1U) << t;
  EXPECT_GE(turns.size(), 2U);  // it does steer round the corner
  // A table controller still needs a table to evaluate without training.
  EXPECT_EQ(run("--quiet --episodes 0 --eval 20"), 2);
}

TEST_F(TrainFast, SimToRealFlagsChangeTheEvaluationAndBadOnesAreRejected)
{
  // The trajectory file (4 decimals of every pose and command) tells the runs apart; the printed
  // figures of 20 s on a straight wall may not.
  const std::string trajectory = (dir_ / "trajectory.csv").string();
  const std::string pd = "--quiet --episodes 0 --controller pd --world straight --eval 20 --trajectory " + trajectory;
  ASSERT_EQ(run(pd), 0) << readFile(dir_ / "out.txt");
  const std::string ideal = readFile(trajectory);
  ASSERT_GT(std::count(ideal.begin(), ideal.end(), '\n'), 100) << ideal;
  ASSERT_EQ(run(pd + " --latency 0 --dropout 0"), 0) << readFile(dir_ / "out.txt");
  EXPECT_EQ(readFile(trajectory), ideal);  // the defaults are the ideal robot
  for (const std::string flags : { " --latency 0.1", " --accel-limits", " --dropout 0.05" })
  {
    ASSERT_EQ(run(pd + flags), 0) << readFile(dir_ / "out.txt");
    EXPECT_NE(readFile(dir_ / "out.txt").find("crash-free 100.0 %"), std::string::npos) << flags;
    const std::string real = readFile(trajectory);
    EXPECT_NE(real, ideal) << flags;
    ASSERT_EQ(run(pd + flags), 0);
    EXPECT_EQ(readFile(trajectory), real) << flags;  // seeded: the same again
  }
  // Randomisation is training's only: the evaluation after it runs under the fixed conditions.
  ASSERT_EQ(run(pd + " --randomise-latency 0,0.15 --randomise-accel-limits 1"), 0) << readFile(dir_ / "out.txt");
  EXPECT_EQ(readFile(trajectory), ideal);
  const std::pair<const char*, const char*> bad[] = {
    { "--latency 2", "--latency must be between 0 and 1 s" },
    { "--dropout -0.1", "--dropout must be between 0 and 1" },
    { "--randomise-latency 0.2,0.1", "--randomise-latency: '0.2,0.1' needs finite MIN <= MAX" },
    { "--randomise-scan-rate 0,10", "scan_rate: [0, 10] must lie within (0, 1000]" },
    { "--randomise-accel-limits 2", "accel_limits: the chance" },
  };
  for (const auto& b : bad)
  {
    EXPECT_EQ(run(pd + " " + b.first), 2) << b.first;
    EXPECT_NE(readFile(dir_ / "out.txt").find(b.second), std::string::npos) << readFile(dir_ / "out.txt");
  }
}

TEST_F(TrainFast, EveryStartIsEvaluatedInAFreshSimulator)
{
  // The last start of paper.yaml evaluated alone and after the seven others gives the same line:
  // each start begins from the simulator's seed and a clock at 0, as a fresh ROS evaluation run
  // (the noise stream and the clock used to carry on from one start to the next).
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd --eval 30"), 0) << readFile(dir_ / "out.txt");
  const std::string all = readFile(dir_ / "out.txt");
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd --eval 30 --eval-start thin_south"), 0)
      << readFile(dir_ / "out.txt");
  const std::string alone = readFile(dir_ / "out.txt");
  const auto line = [](const std::string& text) {
    const auto at = text.find("pd from thin_south");
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  };
  ASSERT_FALSE(line(alone).empty()) << alone;
  EXPECT_EQ(line(all), line(alone));
  EXPECT_EQ(run("--quiet --episodes 0 --controller pd --eval 30 --eval-start nowhere"), 2);
}

TEST_F(TrainFast, EachStartReportsItsFirstLapTime)
{
  // The PD laps paper.yaml from `south` in under 200 s; in 30 s no start can.
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd --eval 200 --eval-start south"), 0)
      << readFile(dir_ / "out.txt");
  std::string text = readFile(dir_ / "out.txt");
  const auto at = text.find("pd from south");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string line = text.substr(at, text.find('\n', at) - at);
  const auto lap_at = line.find("first lap ");
  ASSERT_NE(lap_at, std::string::npos) << line;
  double lap = 0.0;
  ASSERT_EQ(std::sscanf(line.c_str() + lap_at + 10, "%lf", &lap), 1) << line;
  EXPECT_GT(lap, 100.0) << line;
  EXPECT_LT(lap, 200.0) << line;
  EXPECT_NE(line.find("laps 1"), std::string::npos) << line;
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd --eval 30 --eval-start south"), 0)
      << readFile(dir_ / "out.txt");
  text = readFile(dir_ / "out.txt");
  EXPECT_NE(text.find("laps 0  band"), std::string::npos) << text;
  EXPECT_NE(text.find("first lap -\n"), std::string::npos) << text;
}

TEST_F(TrainFast, TheTrajectoryFileHasWhatPlotTrajectoryReads)
{
  const std::string csv = (dir_ / "trajectory.csv").string();
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd --world straight --eval 5 --trajectory " + csv), 0)
      << readFile(dir_ / "out.txt");
  const std::string text = readFile(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')), "start,t,x,y,yaw,state,action,d_right,collision,v,w");
  // 5 s at 10 Hz: about 50 rows after the header; the PD drives at 0.2 m/s.
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 40);
  EXPECT_NE(text.find(",0.2000,"), std::string::npos) << text.substr(0, 400);
}

}  // namespace

namespace
{
// The rows of a CSV file, header first.
std::vector<std::string> csvRows(const std::string& text)
{
  std::istringstream in(text);
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line))
    rows.push_back(line);
  return rows;
}
}  // namespace

TEST_F(TrainFast, CheckpointSelectionKeepsTheBestCheckAndLeavesTrainingUntouched)
{
  const fs::path plain = dir_ / "plain";
  const fs::path selected = dir_ / "selected";
  ASSERT_EQ(run("--quiet --seed 3 --episodes 40 --out " + plain.string()), 0) << readFile(dir_ / "out.txt");
  ASSERT_EQ(run("--quiet --seed 3 --episodes 40 --select-every 10 --select-from 10 --select-seconds 20 "
                "--select-margin 0 --set training.select_robust_to={} --select-worlds gen:3000,straight --out " +
                selected.string()),
            0)
      << readFile(dir_ / "out.txt");
  const std::string out = readFile(dir_ / "out.txt");
  // The training is the same: the last table and every episode row; the tables say how each run
  // was trained (the recipe's selection).
  const auto values = [](const std::string& text) { return text.substr(text.find("\nstates:")); };
  EXPECT_EQ(values(readFile(plain / "q_table.yaml")), values(readFile(selected / "q_table_last.yaml")));
  EXPECT_NE(readFile(plain / "q_table.yaml").find("\n    select_every: 0\n"), std::string::npos);
  EXPECT_NE(readFile(selected / "q_table_last.yaml").find("\n    select_every: 10\n"), std::string::npos);
  EXPECT_EQ(readFile(plain / "episodes.csv"), readFile(selected / "episodes.csv"));
  EXPECT_FALSE(fs::exists(plain / "selection.csv"));
  EXPECT_FALSE(fs::exists(plain / "q_table_last.yaml"));

  // Checks after episodes 10, 20, 30 and 40, each over every start of both worlds, then the mean and
  // the vote of the four.
  const std::vector<std::string> rows = csvRows(readFile(selected / "selection.csv"));
  ASSERT_EQ(rows.size(), 7U) << readFile(selected / "selection.csv");
  EXPECT_EQ(rows[0], "episode,starts,crash_free,band,mean_abs_error,laps,table");
  int best_episode = -1, best_clean = -1;
  double best_band = -1.0;
  std::string best_kind;
  int starts = -1;
  for (std::size_t i = 1; i < rows.size(); ++i)
  {
    int episode = 0, n = 0, clean = 0;
    double band = 0.0;
    ASSERT_EQ(std::sscanf(rows[i].c_str(), "%d,%d,%d,%lf", &episode, &n, &clean, &band), 4) << rows[i];
    const std::string kind = rows[i].substr(rows[i].rfind(',') + 1);
    EXPECT_EQ(kind, i <= 4 ? "checkpoint" : i == 5 ? "mean" : "vote") << rows[i];
    EXPECT_EQ(episode, static_cast<int>(10 * std::min<std::size_t>(i, 4)));
    if (starts < 0)
      starts = n;
    EXPECT_EQ(n, starts);
    EXPECT_LE(clean, n);
    if (clean > best_clean || (clean == best_clean && band > best_band))
    {
      best_episode = episode;
      best_clean = clean;
      best_band = band;
      best_kind = kind;
    }
  }
  EXPECT_GT(starts, 1);
  // q_table.yaml is the best candidate's table, and says so.
  const std::string chosen = readFile(selected / "q_table.yaml");
  EXPECT_NE(chosen.find("episodes_done: " + std::to_string(best_episode) + "\n"), std::string::npos) << chosen;
  const std::string what = best_kind == "checkpoint" ? "episode " + std::to_string(best_episode) :
                                                       "the " + best_kind + " of the checkpoints";
  EXPECT_NE(chosen.find("selection: \"" + what + ", best of 4 checkpoints (every 10 episodes from 10) and their mean "
                        "and vote"),
            std::string::npos)
      << chosen;
  EXPECT_NE(out.find("selected: " + what), std::string::npos) << out;
  EXPECT_NE(readFile(selected / "q_table_last.yaml").find("\n  selection: \"\"\n"), std::string::npos);

  // Every scored checkpoint is kept: the last one is the last table, the chosen one the chosen
  // table but for its selection line.
  const auto kept = [&](int episode) {
    char name[64];
    std::snprintf(name, sizeof(name), "checkpoints/q_table_%06d.yaml", episode);
    return selected / name;
  };
  for (int episode : { 10, 20, 30, 40 })
    EXPECT_TRUE(fs::exists(kept(episode))) << episode;
  EXPECT_EQ(readFile(kept(40)), readFile(selected / "q_table_last.yaml"));
  const auto without_selection = [](const std::string& text) {
    std::istringstream lines(text);
    std::string out, line;
    while (std::getline(lines, line))
      if (line.find("  selection:") != 0)
        out += line + "\n";
    return out;
  };
  if (best_kind == "checkpoint")
  {
    EXPECT_EQ(without_selection(chosen), without_selection(readFile(kept(best_episode))));
    return;
  }
  // A combination: the mean's every value is the mean of the four checkpoints' (the vote's only
  // where it keeps the mean's greedy action); the vote's greedy action one of theirs in every state.
  const auto q_rows = [](const std::string& text) {
    std::vector<std::vector<double>> rows;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
    {
      if (line.rfind("    q: [", 0) != 0)
        continue;
      std::vector<double> row;
      std::istringstream in(line.substr(8));
      for (std::string v; std::getline(in, v, ',');)
        row.push_back(std::stod(v));
      rows.push_back(row);
    }
    return rows;
  };
  const auto greedy = [](const std::vector<double>& q) { return std::max_element(q.begin(), q.end()) - q.begin(); };
  const std::vector<std::vector<double>> combined = q_rows(chosen);
  std::vector<std::vector<std::vector<double>>> checkpoints;
  for (int episode : { 10, 20, 30, 40 })
    checkpoints.push_back(q_rows(readFile(kept(episode))));
  ASSERT_FALSE(combined.empty());
  for (std::size_t st = 0; st < combined.size(); ++st)
  {
    std::vector<double> mean(combined[st].size(), 0.0);
    bool among = false;
    for (const auto& c : checkpoints)
    {
      ASSERT_EQ(c.size(), combined.size());
      for (std::size_t a = 0; a < mean.size(); ++a)
        mean[a] += c[st][a] / 4.0;
      among = among || greedy(c[st]) == greedy(combined[st]);
    }
    if (best_kind == "mean" || greedy(mean) == greedy(combined[st]))
      for (std::size_t a = 0; a < mean.size(); ++a)
        EXPECT_NEAR(combined[st][a], mean[a], 1e-9) << "state " << st;
    else
      EXPECT_TRUE(among) << "state " << st;
  }
}

TEST_F(TrainFast, GeneratedWorldsAreTheFilesGenerateWorldWrites)
{
  // gen:N evaluates on the world generate_world --seed N writes, figure for figure.
  ASSERT_EQ(shell(std::string(GENERATE_WORLD_PATH) + " --seed 3001 --out " + (dir_ / "gen_3001.yaml").string() +
                  " > /dev/null"),
            0);
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd --eval 20 --eval-world " + (dir_ / "gen_3001.yaml").string()), 0)
      << readFile(dir_ / "out.txt");
  const std::string from_file = readFile(dir_ / "out.txt");
  ASSERT_EQ(run("--quiet --episodes 0 --controller pd --eval 20 --eval-world gen:3001"), 0)
      << readFile(dir_ / "out.txt");
  EXPECT_EQ(readFile(dir_ / "out.txt"), from_file);
  EXPECT_NE(from_file.find("greedy summary: controller pd"), std::string::npos) << from_file;
}

TEST_F(TrainFast, ThePresetsSelectionIsOffWhereItHasNothingToChooseOrNowhereToGo)
{
  // The default preset's recipe selects every 100 episodes: 20 episodes hold one checkpoint, the last.
  const fs::path out = dir_ / "short";
  ASSERT_EQ(run("--quiet --seed 3 --episodes 20 --out " + out.string()), 0) << readFile(dir_ / "out.txt");
  EXPECT_NE(readFile(dir_ / "out.txt").find("checkpoint selection off: 20 episodes hold 1 checkpoint(s) of every 100"),
            std::string::npos)
      << readFile(dir_ / "out.txt");
  EXPECT_TRUE(fs::exists(out / "q_table.yaml"));
  EXPECT_FALSE(fs::exists(out / "selection.csv"));
  EXPECT_FALSE(fs::exists(out / "q_table_last.yaml"));
  // Without --out the checkpoints have nowhere to go; an explicit --select-every is an error then
  // (BadSelectionOptionsAreRejected), the preset's is switched off.
  ASSERT_EQ(run("--quiet --seed 3 --set training.episodes=250"), 0) << readFile(dir_ / "out.txt");
  EXPECT_NE(readFile(dir_ / "out.txt").find("the preset's checkpoint selection (select_every 100) is off without --out"),
            std::string::npos)
      << readFile(dir_ / "out.txt");
  EXPECT_NE(readFile(dir_ / "out.txt").find(": 250 episodes"), std::string::npos) << readFile(dir_ / "out.txt");
  // --set reaches the recipe: 4 episodes of the paper preset instead of its 1000.
  const fs::path paper = dir_ / "paper";
  ASSERT_EQ(run("--quiet --preset paper --set training.episodes=4 --out " + paper.string()), 0)
      << readFile(dir_ / "out.txt");
  const std::string rows = readFile(paper / "episodes.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 5) << rows;
  EXPECT_EQ(run("--quiet --set training.episodes=0"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("training.episodes"), std::string::npos) << readFile(dir_ / "out.txt");
}

TEST_F(TrainFast, BadSelectionOptionsAreRejected)
{
  EXPECT_EQ(run("--episodes 10 --select-every 5"), 2);  // nowhere to put the chosen table
  EXPECT_NE(readFile(dir_ / "out.txt").find("--select-every needs --out"), std::string::npos)
      << readFile(dir_ / "out.txt");
  EXPECT_EQ(run("--episodes 10 --select-every -1 --out " + (dir_ / "o").string()), 2);
  EXPECT_EQ(run("--episodes 10 --select-every 5 --select-from 11 --out " + (dir_ / "o").string()), 2);
  EXPECT_EQ(run("--episodes 10 --select-every 5 --select-seconds 0 --out " + (dir_ / "o").string()), 2);
  EXPECT_EQ(run("--episodes 10 --select-every 5 --select-margin 1.5 --out " + (dir_ / "o").string()), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--select-margin must be between 0 and 1"), std::string::npos)
      << readFile(dir_ / "out.txt");
  EXPECT_EQ(run("--episodes 10 --select-every 5 --select-worlds gen:9-3 --out " + (dir_ / "o").string()), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("gen:A-B needs seeds 0 <= A <= B"), std::string::npos)
      << readFile(dir_ / "out.txt");
}

TEST_F(TrainFast, AnOutputFolderTakesOneTrainingAtATime)
{
  const fs::path out = dir_ / "busy";
  fs::create_directories(out);
  // Another run holds the folder's lock (as a learner or train_fast does while it trains).
  const int fd = ::open((out / "train.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string holder = "pid 1 on host elsewhere since 2026-01-01T00:00:00Z, learner /learner\n";
  ASSERT_EQ(::write(fd, holder.data(), holder.size()), static_cast<ssize_t>(holder.size()));
  EXPECT_EQ(run("--quiet --episodes 2 --out " + out.string()), 2);
  const std::string text = readFile(dir_ / "out.txt");
  EXPECT_NE(text.find("output folder '" + out.string() + "' is in use by another training (pid 1 on host elsewhere"),
            std::string::npos)
      << text;
  EXPECT_FALSE(fs::exists(out / "episodes.csv"));
  // Its end (however it ended: the kernel drops the lock of a killed process) frees the folder.
  ::close(fd);
  EXPECT_EQ(run("--quiet --episodes 2 --out " + out.string()), 0) << readFile(dir_ / "out.txt");
  EXPECT_TRUE(fs::exists(out / "q_table.yaml"));
}

TEST_F(TrainFast, AScanRateOutsideTheSimulatorsRangeOrWithoutAStepIsRejected)
{
  for (const char* rate : { "1e9", "1001", "0", "-5" })
  {
    EXPECT_EQ(run(std::string("--quiet --episodes 2 --scan-rate ") + rate), 2) << rate;
    EXPECT_NE(readFile(dir_ / "out.txt").find("--scan-rate must be in (0, 1000] Hz"), std::string::npos)
        << readFile(dir_ / "out.txt");
  }
  // One period of 1000 s (or 1e9 s) is longer than an episode may last: every episode would end at once.
  for (const char* rate : { "1e-3", "1e-9" })
  {
    EXPECT_EQ(run(std::string("--quiet --episodes 2 --scan-rate ") + rate), 2) << rate;
    EXPECT_NE(readFile(dir_ / "out.txt").find("not shorter than episode.time_limit (120 s): no episode would take a step"),
              std::string::npos)
        << readFile(dir_ / "out.txt");
  }
}

TEST_F(TrainFast, CountsPastTheirRangeAreErrorsNotWrapped)
{
  EXPECT_EQ(run("--quiet --episodes 4294967297"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--episodes: out of range"), std::string::npos)
      << readFile(dir_ / "out.txt");
  EXPECT_EQ(run("--quiet --episodes 2 --seed 100000000000000000000"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--seed: out of range"), std::string::npos) << readFile(dir_ / "out.txt");
}

TEST_F(TrainFast, ATableIsDrivenAtTheLinearSpeedItWasTrainedWith)
{
  const fs::path out = dir_ / "slow";
  ASSERT_EQ(run("--quiet --episodes 2 --set linear_speed=0.1 --out " + out.string()), 0) << readFile(dir_ / "out.txt");
  const fs::path trajectory = dir_ / "trajectory.csv";
  ASSERT_EQ(run("--quiet --episodes 0 --table " + (out / "q_table.yaml").string() + " --eval 5 --eval-start south " +
                "--trajectory " + trajectory.string()),
            0)
      << readFile(dir_ / "out.txt");
  std::istringstream csv(readFile(trajectory));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  ASSERT_EQ(line, "start,t,x,y,yaw,state,action,d_right,collision,v,w");
  int rows = 0;
  while (std::getline(csv, line))
  {
    const std::string v = line.substr(0, line.rfind(',')).substr(line.substr(0, line.rfind(',')).rfind(',') + 1);
    if (std::stod(v) != 0.0)  // a stop is 0
    {
      EXPECT_DOUBLE_EQ(std::stod(v), 0.1) << line;
      ++rows;
    }
  }
  EXPECT_GT(rows, 0);
}

TEST_F(TrainFast, TheIturnIsDrivenPastAThinWallSeenEdgeOn)
{
  // Rounding the free end of i_turn.yaml's 5 cm wall, on its line, the scan holds only the few
  // returns of the wall's end face: a good scan, on which the PD must keep driving (with a
  // threshold of 10 returns the robot stopped there for good and the task failed).
  ASSERT_EQ(run("--quiet --world i_turn --episodes 0 --controller pd --eval 60"), 0) << readFile(dir_ / "out.txt");
  EXPECT_NE(readFile(dir_ / "out.txt").find("task i_turn: success"), std::string::npos) << readFile(dir_ / "out.txt");
}
