// The RIB lexer on its own: the tokens it hands a sink, and the positions it keeps, for ASCII
// and binary RIB fed whole or in pieces.
#include <gtest/gtest.h>

#include <bit>
#include <string>
#include <vector>

#include "renderer/rib/NumberText.h"
#include "renderer/rib/RibLexer.h"

namespace ribfarm::rib {
namespace {

std::string bytes(std::initializer_list<int> b) {
  std::string s;
  for (int c : b) s += char(c);
  return s;
}

// Writes every token as one line of text; identifiers with the line the lexer is on. A run
// target, when set, is offered to the lexer's numeric fast paths.
struct RecordingTokens : TokenSink {
  const RibLexer* lexer = nullptr;
  std::vector<std::string> log;
  std::vector<Diagnostic> diagnostics;
  std::vector<SourceLocation> identifierWhere;
  NumberRun run;
  std::vector<std::pair<size_t, bool>> runsDone;

  void identifier(std::string_view name) override {
    log.push_back("id " + std::string(name));
    identifierWhere.emplace_back();
    lexer->locate(identifierWhere.back());
  }
  void numberText(std::string_view text, const NumberText&) override { log.push_back("num " + std::string(text)); }
  void integer(int64_t value, int width) override {
    log.push_back("int " + std::to_string(value) + "/" + std::to_string(width));
  }
  void real(double value) override { log.push_back("real " + std::to_string(value)); }
  void string(std::string_view text) override { log.push_back("str " + std::string(text)); }
  void floatArray(const unsigned char* bigEndian, size_t count) override {
    std::string entry = "floats";
    for (size_t k = 0; k < count; ++k) {
      uint32_t u = 0;
      for (int b = 0; b < 4; ++b) u = (u << 8) | bigEndian[4 * k + size_t(b)];
      entry += " " + std::to_string(std::bit_cast<float>(u));
    }
    log.push_back(entry);
  }
  void arrayBegin() override { log.push_back("["); }
  void arrayEnd() override { log.push_back("]"); }
  void comment(std::string_view text, bool structure) override {
    log.push_back(std::string(structure ? "##" : "#") + std::string(text));
  }
  NumberRun numberRun() override { return run; }
  void numberRunDone(size_t taken, bool overRequest) override {
    runsDone.emplace_back(taken, overRequest);
    run.elementRoom -= taken;
    run.byteRoom -= 4 * taken;
  }
  void report(ErrorCode code, Severity severity, std::string message) override {
    Diagnostic d;
    d.code = code;
    d.severity = severity;
    lexer->locate(d.where);
    d.message = std::move(message);
    diagnostics.push_back(std::move(d));
  }
  void unreadable(ErrorCode code, std::string message) override { report(code, Severity::Error, "unreadable: " + message); }
  void undecodableRequest(ErrorCode code, std::string message) override {
    report(code, Severity::Error, "undecodable: " + message);
  }
};

struct Lexed {
  RecordingTokens tokens;
  ReaderLimits limits;
  RibLexer lexer{tokens, limits, "test.rib"};
  Lexed() { tokens.lexer = &lexer; }
  // Feeds each piece in its own feed() call, then ends the stream.
  std::vector<std::string>& lex(std::initializer_list<std::string_view> pieces) {
    for (std::string_view piece : pieces) lexer.feed(piece.data(), piece.size());
    lexer.finish();
    return tokens.log;
  }
};

using Log = std::vector<std::string>;

TEST(Lexer, AsciiTokens) {
  Lexed l;
  EXPECT_EQ(l.lex({"Sphere 1 -0.5 +2e1 \"a b\" [ 3 ] # note\n##RenderMan RIB\n"}),
            (Log{"id Sphere", "num 1", "num -0.5", "num +2e1", "str a b", "[", "num 3", "]", "# note", "##RenderMan RIB"}));
  EXPECT_TRUE(l.tokens.diagnostics.empty());
}

TEST(Lexer, StringEscapes) {
  Lexed l;
  EXPECT_EQ(l.lex({R"("tab\there" "q\"uote" "\101\n")"}), (Log{"str tab\there", "str q\"uote", "str A\n"}));
}

TEST(Lexer, MalformedNumberIsOneToken) {
  Lexed l;
  EXPECT_EQ(l.lex({"1-2 3"}), (Log{"num 1-2", "num 3"}));
}

TEST(Lexer, LinesAndOffsetsOfTokens) {
  Lexed l;
  const std::string rib = "WorldBegin\n\n  Sphere \"multi\nline\"\nWorldEnd";
  l.lex({rib});
  ASSERT_EQ(l.tokens.identifierWhere.size(), 3u);
  EXPECT_EQ(l.tokens.identifierWhere[0].line, 1);
  EXPECT_EQ(l.tokens.identifierWhere[1].line, 3);
  EXPECT_EQ(l.tokens.identifierWhere[1].offset, 14);
  EXPECT_EQ(l.tokens.identifierWhere[2].line, 5);  // the string's newline counts
  EXPECT_EQ(l.tokens.identifierWhere[2].file, "test.rib");
  EXPECT_EQ(l.lexer.bytesConsumed(), int64_t(rib.size()));
}

TEST(Lexer, SourceMarkerMovesThePositionAndIsNoToken) {
  Lexed l;
  EXPECT_EQ(l.lex({"##ribfarm-source 57 \"shot.rib\"\nSphere\n"}), (Log{"id Sphere"}));
  EXPECT_EQ(l.tokens.identifierWhere[0].file, "shot.rib");
  EXPECT_EQ(l.tokens.identifierWhere[0].line, 57);
}

TEST(Lexer, StringSplitAcrossTwoFeeds) {
  Lexed l;
  EXPECT_EQ(l.lex({"Option \"sea", "rch\" \"str"}), (Log{"id Option", "str search"}));
  ASSERT_EQ(l.tokens.diagnostics.size(), 1u);
  EXPECT_EQ(l.tokens.diagnostics[0].message, "unreadable: unterminated string at end of stream");
}

TEST(Lexer, TokensSplitAtEveryByte) {
  const std::string rib = "Translate 1.5 -2 3\nAttribute \"identifier\" \"name\" \"a\\tb\"\n";
  Lexed whole;
  whole.lex({rib});
  Lexed pieces;
  for (char c : rib) pieces.lexer.feed(&c, 1);
  pieces.lexer.finish();
  EXPECT_EQ(pieces.tokens.log, whole.tokens.log);
  EXPECT_EQ(pieces.lexer.line(), 3);
}

TEST(Lexer, BinaryFloatArray) {
  Lexed l;
  // 0310 n: float array of n big-endian floats (1.0, -2.5).
  EXPECT_EQ(l.lex({bytes({0310, 2, 0x3f, 0x80, 0, 0, 0xc0, 0x20, 0, 0})}), (Log{"floats 1.000000 -2.500000"}));
  EXPECT_TRUE(l.lexer.sawBinary());
}

TEST(Lexer, BinaryFloatArraySplitAcrossFeeds) {
  Lexed l;
  std::string array = bytes({0310, 2, 0x3f, 0x80, 0, 0, 0xc0, 0x20, 0, 0});
  EXPECT_EQ(l.lex({array.substr(0, 5), array.substr(5)}), (Log{"floats 1.000000 -2.500000"}));
}

TEST(Lexer, BinaryNumbersStringsAndDefinitions) {
  Lexed l;
  std::string rib = bytes({0246, 1, 0226}) + "Sphere" + bytes({0314, 1}) +  // define and use request 1
                    bytes({0200, 0xff, 0205, 0xff, 0x00}) +                  // int8 -1, fixed point -1
                    bytes({0315, 7, 0222}) + "Kd" + bytes({0317, 7});       // define and use string 7
  EXPECT_EQ(l.lex({rib}), (Log{"id Sphere", "int -1/1", "real -1.000000", "str Kd"}));
  EXPECT_EQ(l.tokens.identifierWhere[0].line, 0);  // binary RIB has no lines
}

TEST(Lexer, BinaryRequestCodeUsedBeforeDefinition) {
  Lexed l;
  EXPECT_EQ(l.lex({bytes({0314, 9})}), Log{});
  ASSERT_EQ(l.tokens.diagnostics.size(), 1u);
  EXPECT_EQ(l.tokens.diagnostics[0].message, "undecodable: binary request code 9 used before it was defined");
}

TEST(Lexer, AsciiNumberRunFillsTheArrayDirectly) {
  Lexed l;
  FloatArray floats;
  l.tokens.run = {&floats, nullptr, 100, 400, true};
  EXPECT_EQ(l.lex({"1 2.5\n-3 ]"}), (Log{"]"}));
  EXPECT_EQ(floats, (FloatArray{1, 2.5f, -3}));
  EXPECT_EQ(l.tokens.runsDone, (std::vector<std::pair<size_t, bool>>{{3, false}}));
  EXPECT_EQ(l.lexer.line(), 2);
}

// A binary integer run stops at the request limit and says so, so that the limit is reported
// where the run began.
TEST(Lexer, BinaryIntegerRunStopsAtTheRequestLimit) {
  Lexed l;
  IntArray ints;
  l.tokens.run = {nullptr, &ints, 100, 8, true};
  // The value past the limit is left to the one-by-one path.
  EXPECT_EQ(l.lex({bytes({0200, 1, 0200, 200, 0200, 3})}), Log{"int 3/1"});
  EXPECT_EQ(ints, (IntArray{1, 200}));  // positional: one byte read as unsigned
  ASSERT_GE(l.tokens.runsDone.size(), 1u);
  EXPECT_EQ(l.tokens.runsDone[0], (std::pair<size_t, bool>{2, true}));
}

TEST(Lexer, BinaryStringPastTheLimitStopsTheStream) {
  Lexed l;
  l.limits.maxStringBytes = 4;
  EXPECT_EQ(l.lex({bytes({0240, 5}) + "hello" + "Sphere"}), Log{});
  EXPECT_TRUE(l.lexer.stopped());
  ASSERT_EQ(l.tokens.diagnostics.size(), 1u);
  EXPECT_EQ(l.tokens.diagnostics[0].code, ErrorCode::Limit);
}

TEST(Lexer, UnexpectedCharacter) {
  Lexed l;
  EXPECT_EQ(l.lex({"Sphere @ 1"}), (Log{"id Sphere", "num 1"}));
  ASSERT_EQ(l.tokens.diagnostics.size(), 1u);
  EXPECT_EQ(l.tokens.diagnostics[0].message, "unreadable: unexpected character '@'");
  EXPECT_EQ(l.tokens.diagnostics[0].where.offset, 7);
}

}  // namespace
}  // namespace ribfarm::rib
