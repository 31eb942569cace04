#include "input_script.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace skitter::game {
namespace {

TEST(InputScript, ParsesEveryEventKindWithCommentsAndBlankLines) {
  const auto events = parse_input_script(
      "# a comment\n"
      "0     down W\n"
      "\n"
      "1.5   up W   # trailing comment\r\n"
      "1.5   tap F2\n"
      "2     drag 120 -30\n"
      "2.25  wheel -2\n"
      "3     down Shift\n"
      "9     quit",
      "test.script");
  ASSERT_EQ(events.size(), 7u);
  EXPECT_EQ(events[0].type, InputEventType::kKeyDown);
  EXPECT_EQ(events[0].key, Key::kW);
  EXPECT_EQ(events[1].time, 1.5);
  EXPECT_EQ(events[1].type, InputEventType::kKeyUp);
  EXPECT_EQ(events[2].type, InputEventType::kKeyTap);
  EXPECT_EQ(events[2].key, Key::kF2);
  EXPECT_EQ(events[3].type, InputEventType::kDrag);
  EXPECT_EQ(events[3].dx, 120.0f);
  EXPECT_EQ(events[3].dy, -30.0f);
  EXPECT_EQ(events[4].type, InputEventType::kWheel);
  EXPECT_EQ(events[4].dy, -2.0f);
  EXPECT_EQ(events[5].key, Key::kShift);
  EXPECT_EQ(events[6].type, InputEventType::kQuit);
  EXPECT_EQ(events[6].time, 9.0);
}

TEST(InputScript, RejectsMalformedLinesNamingFileLineAndReason) {
  struct Case {
    const char* text;
    const char* reason;
  };
  const Case cases[] = {
      {"0 down W\nabc down W\n", ":2: 'abc' is not a time"},
      {"-1 down W\n", ":1: '-1' is not a time"},
      {"nan down W\n", ":1: 'nan' is not a time"},
      {"2 down W\n1 up W\n", ":2: time goes backwards"},
      {"0\n", ":1: missing event"},
      {"0 jump\n", ":1: unknown event 'jump'"},
      {"0 down Z\n", ":1: unknown key 'Z'"},
      {"0 down\n", ":1: 'down' takes 1 argument"},
      {"0 drag 1\n", ":1: 'drag' takes 2 arguments"},
      {"0 drag 1 x\n", ":1: 'x' is not a number"},
      {"0 wheel 1e9\n", ":1: '1e9' is not a number"},
      {"0 quit now\n", ":1: 'quit' takes 0 arguments"},
  };
  for (const Case& c : cases) {
    try {
      parse_input_script(c.text, "bad.script");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const ScriptError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("bad.script:", 0), 0u) << message;
      EXPECT_NE(message.find(c.reason), std::string::npos) << message << " lacks " << c.reason;
    }
  }
}

TEST(InputScript, EchoedWordsAreCutAndEscaped) {
  // A 500 KB word with terminal escape bytes, as event, key, time and number.
  const std::string word = std::string(500000, 'x') + "\x1b[2J";
  const std::string escape = "\x1b]0;title\x07";
  for (const std::string& text :
       {"0 " + word + "\n", "0 down " + word + "\n", word + " down W\n", "0 wheel " + word + "\n",
        "0 " + escape + "\n", "0 down " + escape + "\n"}) {
    try {
      parse_input_script(text, "bad.script");
      ADD_FAILURE() << "accepted";
    } catch (const ScriptError& e) {
      const std::string message = e.what();
      EXPECT_LT(message.size(), 200u) << message.substr(0, 200);
      EXPECT_EQ(message.find('\x1b'), std::string::npos) << message.substr(0, 200);
      EXPECT_EQ(message.find('\x07'), std::string::npos) << message.substr(0, 200);
    }
  }
}

TEST(InputScript, LoadsFilesAndRejectsMissingOnes) {
  const auto path = std::filesystem::temp_directory_path() / "skitter_input_script_test.script";
  {
    std::ofstream out(path);
    out << "0 down W\n1 up W\n";
  }
  EXPECT_EQ(load_input_script(path).size(), 2u);
  std::filesystem::remove(path);
  EXPECT_THROW(load_input_script(path), ScriptError);
}

TEST(InputScriptPlayer, HandsOutEachEventOnceWhenDue) {
  InputScriptPlayer player(parse_input_script("0 down W\n0.5 up W\n1.0 tap F1\n", "s"));
  EXPECT_EQ(player.due(0.0).size(), 1u);
  EXPECT_EQ(player.due(0.0).size(), 0u);
  EXPECT_EQ(player.due(0.49).size(), 0u);
  EXPECT_EQ(player.due(2.0).size(), 2u);
  EXPECT_TRUE(player.finished());
}

}  // namespace
}  // namespace skitter::game
