#include <gtest/gtest.h>

#include <string>

#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{
namespace
{
YamlReader reader()
{
  return YamlReader("f.yaml", "test", "f.yaml: ", 1U << 20U);
}

// The message of what `read` throws for the map `text`, or "".
template <typename Read>
std::string errorOf(const std::string& text, Read read)
{
  try
  {
    YamlMap m(reader(), YAML::Load(text), "s");
    read(m);
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}

TEST(YamlMap, TypedGettersCheckTypeAndRange)
{
  YamlMap m(reader(), YAML::Load("a: 0.5\nn: 3\nb: true\nw: word\nl: [1, 2]\nc: two"), "s");
  EXPECT_EQ(m.number("a", Range::between(0, 1)), 0.5);
  EXPECT_EQ(m.integer("n", Range::atLeast(1)), 3);
  EXPECT_TRUE(m.boolean("b"));
  EXPECT_EQ(m.string("w"), "word");
  EXPECT_EQ(m.numberList("l", 2), (std::vector<double>{ 1, 2 }));
  EXPECT_EQ(m.choice<int>("c", { { "one", 1 }, { "two", 2 } }), 2);
  m.finish();
  EXPECT_EQ(errorOf("a: 1.5", [](YamlMap& m) { m.number("a", Range::between(0, 1)); }),
            "f.yaml: line 1: 's.a' must be a number between 0 and 1, got 1.5");
  EXPECT_EQ(errorOf("n: 2.5", [](YamlMap& m) { m.integer("n"); }), "f.yaml: line 1: 's.n' must be an integer, got 2.5");
  EXPECT_EQ(errorOf("c: three", [](YamlMap& m) { m.choice<int>("c", { { "one", 1 }, { "two", 2 } }); }),
            "f.yaml: line 1: 's.c' must be one or two, got 'three'");
  EXPECT_EQ(errorOf("l: [1]", [](YamlMap& m) { m.numberList("l", 2); }),
            "f.yaml: line 1: 's.l' must be a list of 2 numbers");
  EXPECT_EQ(errorOf("s: 3", [](YamlMap& m) { m.subMap("s"); }), "f.yaml: line 1: 's.s' must be a map");
}

TEST(YamlMap, BooleansAndNumbersAreNotEachOther)
{
  EXPECT_EQ(errorOf("a: true", [](YamlMap& m) { m.number("a"); }), "f.yaml: line 1: 's.a' must be a number, got 'true'");
  EXPECT_EQ(errorOf("a: .nan", [](YamlMap& m) { m.number("a"); }), "f.yaml: line 1: 's.a' must be finite");
  for (const char* text : { "b: 1", "b: 0", "b: maybe" })
  {
    EXPECT_EQ(errorOf(text, [](YamlMap& m) { m.boolean("b"); }), "f.yaml: line 1: 's.b' must be true or false") << text;
  }
}

TEST(YamlMap, FallbacksForAbsentKeysUnlessComplete)
{
  YamlMap m(reader(), YAML::Load("a: 1"), "s");
  EXPECT_EQ(m.number("b", 7.0), 7.0);
  EXPECT_EQ(m.number("a", 7.0), 1.0);
  EXPECT_EQ(m.string("w", "x"), "x");
  EXPECT_EQ(m.subMap("absent").has("k"), false);
  m.finish();
  EXPECT_EQ(errorOf("a: 1", [](YamlMap& m) { m.complete().number("b", 7.0); }), "f.yaml: line 1: missing 's.b'");
  EXPECT_EQ(errorOf("a: 1", [](YamlMap& m) { m.complete().subMap("t"); }), "f.yaml: line 1: missing 's.t'");
}

TEST(YamlMap, EveryKeyAtEveryLevelMustBeRead)
{
  const std::string text = "a: 1\nsub:\n  x: 1\n  y: {deep: 1}\n";
  // A map value is no excuse: an unknown key is an error whatever it holds.
  try
  {
    YamlMap m(reader(), YAML::Load(text));
    m.number("a");
    YamlMap sub = m.subMap("sub");
    sub.number("x");
    m.finish();
    sub.finish("x");
    FAIL() << "accepted sub.y";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(std::string(e.what()), "f.yaml: line 4: unknown key 'sub.y' (x)");
    EXPECT_EQ(e.file(), "f.yaml");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "sub.y");
  }
  EXPECT_EQ(errorOf("a: 1\nb: {c: 1}", [](YamlMap& m) {
              m.number("a");
              m.finish();
            }),
            "f.yaml: line 2: unknown key 's.b'");
}

}  // namespace
}  // namespace wallfollow_rl
