#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/q_table_file.hpp"

namespace wallfollow_rl
{
namespace
{
namespace fs = std::filesystem;

class QTableIo : public ::testing::Test
{
protected:
  void SetUp() override
  {
    char tmpl[] = "/tmp/wallfollow_rl_q_table_XXXXXX";
    dir_ = ::mkdtemp(tmpl);
  }
  void TearDown() override
  {
    fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const
  {
    return (fs::path(dir_) / name).string();
  }
  static QTableFile sample()
  {
    QTableFile f;
    for (int s = 0; s < kNumStates; ++s)
    {
      for (int a = 0; a < kNumActions; ++a)
      {
        f.table.at(s, a) = (s - 30) * 0.1 + a / 3.0;
      }
    }
    f.table.at(7, 2) = -1e-300;
    f.table.at(8, 0) = 12.5;
    f.metadata.algorithm = "double_q";
    f.metadata.package_version = "0.1.0";
    f.metadata.world = "paper";
    f.metadata.episodes_done = 15;
    f.metadata.episodes_total = 100;
    f.metadata.seed = 7;
    f.metadata.sim_seed = 8;
    f.metadata.config.agent.strategy.alpha = 0.2;
    f.metadata.config.agent.decision = DecisionMode::kOnStateChange;
    f.extra_tables["q_a"] = f.table;
    f.extra_tables["q_b"].fill(0.25);
    return f;
  }
  // Writes the sample with `from` replaced by `to` and returns the loader's error message.
  std::string errorAfterEdit(const std::string& from, const std::string& to)
  {
    std::string text = qTableToYaml(sample());
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string p = path("bad.yaml");
    std::ofstream(p) << text;
    try
    {
      loadQTable(p);
    }
    catch (const QTableError& e)
    {
      return e.what();
    }
    return "";
  }
  std::string dir_;
};

TEST_F(QTableIo, RoundTripIsExact)
{
  const QTableFile f = sample();
  saveQTable(path("q.yaml"), f);
  const QTableFile g = loadQTable(path("q.yaml"));
  EXPECT_TRUE(g.table == f.table);
  EXPECT_EQ(g.metadata.algorithm, "double_q");
  EXPECT_EQ(g.metadata.world, "paper");
  EXPECT_EQ(g.metadata.episodes_done, 15);
  EXPECT_EQ(g.metadata.episodes_total, 100);
  EXPECT_EQ(g.metadata.seed, 7U);
  EXPECT_EQ(g.metadata.sim_seed, 8U);
  EXPECT_EQ(describeAgentConfig(g.metadata.config.agent), describeAgentConfig(f.metadata.config.agent));
  ASSERT_EQ(g.extra_tables.size(), 2U);
  EXPECT_TRUE(g.extra_tables.at("q_a") == f.table);
  EXPECT_EQ(g.extra_tables.at("q_b").at(59, 4), 0.25);
}

TEST_F(QTableIo, FileCarriesLabelsAndActionNames)
{
  const std::string text = qTableToYaml(sample());
  EXPECT_NE(text.find("label: right=good front=far diag=close left=far"), std::string::npos);
  EXPECT_NE(text.find("actions: [hard_left, slight_left, straight, slight_right, hard_right]"), std::string::npos);
}

TEST_F(QTableIo, AtomicWriteReplacesAndLeavesNoTemporaryFile)
{
  saveQTable(path("q.yaml"), sample());
  QTableFile f = sample();
  f.metadata.episodes_done = 16;
  saveQTable(path("q.yaml"), f);
  EXPECT_EQ(loadQTable(path("q.yaml")).metadata.episodes_done, 16);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_))
  {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST_F(QTableIo, WriteIntoMissingDirectoryNamesThePath)
{
  try
  {
    saveQTable(path("no/such/dir/q.yaml"), sample());
    FAIL() << "no error";
  }
  catch (const QTableError& e)
  {
    EXPECT_NE(std::string(e.what()).find("no/such/dir/q.yaml"), std::string::npos) << e.what();
  }
}

TEST_F(QTableIo, RefusesToWriteNonFiniteValues)
{
  QTableFile f = sample();
  f.table.at(3, 1) = std::nan("");
  EXPECT_THROW(saveQTable(path("q.yaml"), f), QTableError);
  EXPECT_FALSE(fs::exists(path("q.yaml")));
}

TEST_F(QTableIo, RejectsMalformedTablesNamingFileAndField)
{
  const std::string file = path("bad.yaml");
  std::string e = errorAfterEdit("q: [12.5, ", "q: [.nan, ");
  EXPECT_NE(e.find(file), std::string::npos) << e;
  EXPECT_NE(e.find("states[8].q[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("must be finite"), std::string::npos) << e;

  e = errorAfterEdit("label: right=close front=close diag=close left=far", "label: right=close");
  EXPECT_NE(e.find("states[1].label"), std::string::npos) << e;

  e = errorAfterEdit("index: 5\n", "index: 6\n");
  EXPECT_NE(e.find("states[5].index"), std::string::npos) << e;

  e = errorAfterEdit("hard_right]", "hard_rite]");
  EXPECT_NE(e.find("actions[4]"), std::string::npos) << e;

  e = errorAfterEdit("format: wallfollow_rl/q_table", "format: something");
  EXPECT_NE(e.find("'format'"), std::string::npos) << e;

  e = errorAfterEdit("metadata:", "colour: red\nmetadata:");
  EXPECT_NE(e.find("unknown key 'colour'"), std::string::npos) << e;

  e = errorAfterEdit("  algorithm: double_q\n", "");
  EXPECT_NE(e.find("missing 'metadata.algorithm'"), std::string::npos) << e;

  e = errorAfterEdit("episodes_done: 15", "episodes_done: many");
  EXPECT_NE(e.find("metadata.episodes_done"), std::string::npos) << e;

  e = errorAfterEdit("[", "{");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
}

// An unknown key in a table file: the error names the file, the key's line and the key.
TEST_F(QTableIo, UnknownKeyNamesFileLineAndKey)
{
  std::string text = qTableToYaml(sample());
  const std::size_t at = text.find("  algorithm: double_q\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "  algoritm: double_q\n");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  const std::string p = path("misspelt.yaml");
  std::ofstream(p) << text;
  try
  {
    loadQTable(p);
    FAIL() << "accepted a misspelt key";
  }
  catch (const ConfigError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(
        what.find("Q-table file '" + p + "': line " + std::to_string(line) + ": unknown key 'metadata.algoritm'"),
        std::string::npos)
        << what;
    EXPECT_EQ(e.file(), p);
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.field(), "metadata.algoritm");
  }
}

TEST_F(QTableIo, RejectsWrongShapes)
{
  std::string text = qTableToYaml(sample());
  // Drop the last state entry: 59 states.
  const std::size_t last = text.rfind("  - index: 59");
  const std::size_t extra = text.find("extra_tables:");
  const std::string short_text = text.substr(0, last) + text.substr(extra);
  try
  {
    qTableFromYaml(short_text, "short.yaml");
    FAIL() << "accepted 59 states";
  }
  catch (const QTableError& e)
  {
    EXPECT_NE(std::string(e.what()).find("short.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("60 entries, got 59"), std::string::npos) << e.what();
  }
  const std::string four = errorAfterEdit("q: [12.5, ", "q: [");
  EXPECT_NE(four.find("states[8].q"), std::string::npos) << four;
  EXPECT_NE(four.find("list of 5 values"), std::string::npos) << four;
}

TEST_F(QTableIo, MissingFileIsAClearError)
{
  try
  {
    loadQTable(path("absent.yaml"));
    FAIL() << "no error";
  }
  catch (const QTableError& e)
  {
    EXPECT_NE(std::string(e.what()).find("absent.yaml': cannot be opened"), std::string::npos) << e.what();
  }
}

TEST_F(QTableIo, ADirectoryOrABinaryFileIsNamedForWhatItIs)
{
  const auto error = [](const std::string& file) {
    try
    {
      loadQTable(file);
    }
    catch (const QTableError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(dir_), "Q-table file '" + dir_ + "': is a directory, not a Q-table file");
  const std::string binary = path("table.bin");
  std::ofstream(binary, std::ios::binary) << std::string(
      "\x7f"
      "ELF\x02\x01\x01\0\0",
      9);
  EXPECT_EQ(error(binary), "Q-table file '" + binary + "': is binary (a NUL byte at offset 7), not a YAML Q-table");
}

TEST(QTable, FormatDoubleRoundTrips)
{
  for (double v : { 0.1, 1.0 / 3.0, -1e-300, 123456789.125, 0.0, -0.0, 5.0 })
  {
    EXPECT_EQ(std::strtod(formatDouble(v).c_str(), nullptr), v) << formatDouble(v);
  }
  EXPECT_EQ(formatDouble(0.1), "0.1");
  EXPECT_EQ(formatDouble(5.0), "5");
  EXPECT_EQ(formatDouble(30.0), "30");
  EXPECT_EQ(formatDouble(-100.0), "-100");
  EXPECT_EQ(formatDouble(1e-300), "1e-300");
}

TEST(QTable, StartsAtZeroAndChecksFiniteness)
{
  QTable q;
  EXPECT_EQ(q.at(59, 4), 0.0);
  EXPECT_TRUE(q.allFinite());
  q.at(0, 0) = INFINITY;
  EXPECT_FALSE(q.allFinite());
}

}  // namespace
}  // namespace wallfollow_rl
