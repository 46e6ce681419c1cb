// Every mistake in a graph file gets one message naming the file, the pass and the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "base/error.h"
#include "fake_passes.h"
#include "graph/graph_file.h"
#include "graph/renderer.h"
#include "input_error.h"
#include "scene/view_settings.h"
#include "test_paths.h"

namespace dof::test {
namespace {

std::string compileError(const std::string& json) {
  return inputErrorOf([&] { compileFake(json); });
}

TEST(GraphValidation, MalformedJsonGivesLineAndColumn) {
  const auto message =
      inputErrorOf([] { parseGraphText("{\n  \"passes\": [\n    {\"name\": }\n", "bad.json"); });
  EXPECT_NE(message.find("bad.json: "), std::string::npos) << message;
  EXPECT_NE(message.find("malformed JSON at line 3, column 14"), std::string::npos) << message;
}

TEST(GraphValidation, NumberOverflowIsMalformedJsonNotACrash) {
  // Found by tests/fuzz/graph_file_fuzzer: nlohmann throws out_of_range here, not parse_error.
  const auto message =
      inputErrorOf([] { parseGraphText("{\"passes\": [], \"x\": 1e999}", "big.json"); });
  EXPECT_NE(message.find("big.json: malformed JSON: "), std::string::npos) << message;
  EXPECT_NE(message.find("number overflow"), std::string::npos) << message;
}

TEST(GraphValidation, UnknownPassTypeSuggestsTheNearest) {
  const auto m =
      compileError(R"({"passes": [{"name": "p", "type": "pipee"}], "outputs": ["p.out"]})");
  EXPECT_NE(
      m.find("test.json: pass 'p': field 'type': unknown pass type 'pipee' (did you mean 'pipe'?)"),
      std::string::npos)
      << m;
}

TEST(GraphValidation, UnknownParameter) {
  const auto m = compileError(
      R"({"passes": [{"name": "s", "type": "source", "params": {"gian": 2}}], "outputs": ["s.out"]})");
  EXPECT_NE(m.find("pass 's': field 'gian': unknown parameter (did you mean 'gain'?)"),
            std::string::npos)
      << m;
}

TEST(GraphValidation, MistypedParameter) {
  const auto m = compileError(
      R"({"passes": [{"name": "s", "type": "source", "params": {"gain": "high"}}], "outputs": ["s.out"]})");
  EXPECT_NE(m.find("pass 's': field 'gain': expected float, got \"high\""), std::string::npos) << m;
}

TEST(GraphValidation, OutOfRangeParameter) {
  const auto m = compileError(
      R"({"passes": [{"name": "s", "type": "source", "params": {"gain": 11}}], "outputs": ["s.out"]})");
  EXPECT_NE(m.find("pass 's': field 'gain': value 11 is outside [0, 10]"), std::string::npos) << m;
  const auto e = compileError(
      R"({"passes": [{"name": "s", "type": "source", "params": {"mode": "c"}}], "outputs": ["s.out"]})");
  EXPECT_NE(e.find("field 'mode': 'c' is not one of {a, b}"), std::string::npos) << e;
}

TEST(GraphValidation, DuplicatePassName) {
  const auto m = inputErrorOf([] {
    parseGraphText(R"({"passes": [{"name": "s", "type": "source"}, {"name": "s", "type": "source"}],
                       "outputs": ["s.out"]})",
                   "dup.json");
  });
  EXPECT_NE(m.find("dup.json: pass 's': field 'name': duplicate pass name"), std::string::npos)
      << m;
}

TEST(GraphValidation, ConnectionToMissingPassOrSlot) {
  const auto pass = compileError(R"({"passes": [{"name": "p", "type": "pipe"}],
      "connections": [{"from": "nope.out", "to": "p.in"}], "outputs": ["p.out"]})");
  EXPECT_NE(pass.find("field 'connections[0]': from 'nope.out': no pass named 'nope'"),
            std::string::npos)
      << pass;
  const auto slot =
      compileError(R"({"passes": [{"name": "s", "type": "source"}, {"name": "p", "type": "pipe"}],
      "connections": [{"from": "s.out", "to": "p.inn"}], "outputs": ["p.out"]})");
  EXPECT_NE(
      slot.find(
          "pass 'p': field 'connections[0]': to 'p.inn': no input slot 'inn' (did you mean 'in'?)"),
      std::string::npos)
      << slot;
}

TEST(GraphValidation, UnconnectedInput) {
  const auto m =
      compileError(R"({"passes": [{"name": "p", "type": "pipe"}], "outputs": ["p.out"]})");
  EXPECT_NE(m.find("pass 'p': field 'in': input is not connected"), std::string::npos) << m;
}

TEST(GraphValidation, MismatchedKindAndFormat) {
  const auto kind = compileError(
      R"({"passes": [{"name": "b", "type": "buffer_source"}, {"name": "p", "type": "pipe"}],
      "connections": [{"from": "b.out", "to": "p.in"}], "outputs": ["p.out"]})");
  EXPECT_NE(kind.find("pass 'p': field 'in': expects a texture2d but 'b.out' is a buffer"),
            std::string::npos)
      << kind;
  const auto format = compileError(
      R"({"passes": [{"name": "s", "type": "source"}, {"name": "c", "type": "color_pipe"}],
      "connections": [{"from": "s.out", "to": "c.in"}], "outputs": ["c.out"]})");
  EXPECT_NE(format.find("pass 'c': field 'in': expects format rgba16f but 's.out' is r32f"),
            std::string::npos)
      << format;
}

TEST(GraphValidation, CycleNamesItsPasses) {
  const auto m =
      compileError(R"({"passes": [{"name": "s", "type": "source"}, {"name": "a", "type": "join"},
      {"name": "b", "type": "pipe"}],
      "connections": [{"from": "s.out", "to": "a.a"}, {"from": "b.out", "to": "a.b"}, {"from": "a.out", "to": "b.in"}],
      "outputs": ["b.out"]})");
  EXPECT_NE(m.find("cycle: "), std::string::npos) << m;
  EXPECT_TRUE(m.find("a -> b -> a") != std::string::npos ||
              m.find("b -> a -> b") != std::string::npos)
      << m;
}

TEST(GraphValidation, NoMarkedOutput) {
  const auto none = inputErrorOf(
      [] { parseGraphText(R"({"passes": [{"name": "s", "type": "source"}]})", "o.json"); });
  EXPECT_NE(none.find("o.json: field 'outputs': no marked output"), std::string::npos) << none;
  const auto empty = inputErrorOf([] {
    parseGraphText(R"({"passes": [{"name": "s", "type": "source"}], "outputs": []})", "o.json");
  });
  EXPECT_NE(empty.find("no marked output"), std::string::npos) << empty;
  const auto wrong =
      compileError(R"({"passes": [{"name": "s", "type": "source"}], "outputs": ["s.color"]})");
  EXPECT_NE(wrong.find("'s.color': pass 's' has no output 'color'"), std::string::npos) << wrong;
  const auto buffer =
      compileError(R"({"passes": [{"name": "b", "type": "buffer_source"}], "outputs": ["b.out"]})");
  EXPECT_NE(buffer.find("field 'outputs': 'b.out' is a buffer; a graph output is an image"),
            std::string::npos)
      << buffer;
}

TEST(GraphValidation, SizeZeroOrOverTheLimit) {
  const std::string g = R"({"passes": [{"name": "s", "type": "source"}], "outputs": ["s.out"]})";
  EXPECT_NE(inputErrorOf([&] {
              compileFake(g, {0, 64});
            }).find("field 'size': 0x64 is outside 1..16384"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] {
              compileFake(g, {64, 16385});
            }).find("64x16385 is outside 1..16384"),
            std::string::npos);
}

TEST(GraphValidation, UnknownTopLevelFieldAndBadSetOverride) {
  const auto top =
      inputErrorOf([] { parseGraphText(R"({"pases": [], "outputs": ["a.b"]})", "t.json"); });
  EXPECT_NE(top.find("t.json: field 'pases': unknown top-level field (did you mean 'passes'?)"),
            std::string::npos)
      << top;
  GraphFile g = parseGraphText(
      R"({"passes": [{"name": "s", "type": "source"}], "outputs": ["s.out"]})", "t.json");
  const auto set = inputErrorOf([&] { applyOverride(g, "x.gain=3"); });
  EXPECT_NE(set.find("--set x.gain=3: no pass named 'x' in t.json"), std::string::npos) << set;
  applyOverride(g, "s.gain=3");
  EXPECT_EQ(g.passes[0].params["gain"], 3);
  applyOverride(g, "camera.position=[0,1,5]");
  EXPECT_EQ(g.camera["position"], nlohmann::json::parse("[0,1,5]"));
  applyOverride(g, "s.mode=b");  // not JSON: taken as a string
  EXPECT_EQ(g.passes[0].params["mode"], "b");
}

TEST(GraphValidation, ASetThatTurnsASlotOffLeavesItsConnectionsOut) {
  // The default graph connects coc.coc to normalize.coc; with sky_fill false normalize has no
  // such input, and a --set must not leave the graph refused for the connection the file made.
  PassRegistry registry = PassRegistry::withBuiltins();
  const std::string path = sourceDir() + "/graphs/ppll_dof.json";
  auto compiled = [&](std::vector<std::string> overrides) {
    return compileGraph(loadGraphFile(path, overrides, registry), registry, {{64, 64}});
  };
  EXPECT_TRUE(compiled({}).droppedConnections.empty());
  const CompiledGraph noSkyFill = compiled({"normalize.sky_fill=false"});
  ASSERT_EQ(noSkyFill.droppedConnections.size(), 1u);
  EXPECT_EQ(noSkyFill.droppedConnections[0].text(),
            "coc.coc -> normalize.coc ('normalize' has no input 'coc' with its params as set)");
  EXPECT_EQ(toDot(noSkyFill).find("\"coc\" -> \"normalize\""), std::string::npos);
  EXPECT_NE(toDot(compiled({})).find("\"coc\" -> \"normalize\""), std::string::npos);
  EXPECT_FALSE(noSkyFill.passes[noSkyFill.findPass("coc")].culled);  // splat reads it too
  EXPECT_FALSE(noSkyFill.passes[noSkyFill.findPass("normalize")].culled);
  const CompiledGraph noCoc = compiled({"normalize.sky_fill=false", "splat.sharp_spread=false"});
  EXPECT_EQ(noCoc.droppedConnections.size(), 2u);
  EXPECT_TRUE(noCoc.passes[noCoc.findPass("coc")].culled);  // nothing else reads it

  // An input left without its connection is refused, saying which --set took it.
  const auto m = inputErrorOf([&] { compiled({"pinhole.part_coc_px=0"}); });
  EXPECT_NE(m.find("pass 'sort': field 'pinhole_part_index': input is not connected: "
                   "pinhole.part_index left out, 'pinhole' has no output 'part_index' with its "
                   "params as set"),
            std::string::npos)
      << m;

  // A slot the pass declares with no params at all is still a mistake of the file's.
  GraphFile g = parseGraphText(
      R"({"passes": [{"name": "s", "type": "source"}, {"name": "p", "type": "pipe"}],
          "connections": [{"from": "s.nope", "to": "p.in"}], "outputs": ["p.out"]})",
      "t.json");
  applyOverride(g, "s.gain=2");
  const auto typo = inputErrorOf([&] { compileGraph(g, fakeRegistry(), {{64, 64}}); });
  EXPECT_NE(typo.find("no output slot 'nope'"), std::string::npos) << typo;
}

TEST(GraphValidation, TheSchemaKnowsTheFieldsTheLoaderReads) {
  // graphs/graph.schema.json forbids fields it does not list: an editor validating against it
  // would reject a valid graph with a camera or background field the loader reads and the
  // schema lacks (camera.focus was one). The two lists must be the same.
  std::ifstream file(sourceDir() + "/graphs/graph.schema.json");
  const nlohmann::json schema = nlohmann::json::parse(file);
  auto fieldsOf = [&](const char* block) {
    std::vector<std::string> names;
    for (const auto& [name, _] : schema["properties"][block]["properties"].items())
      names.push_back(name);
    std::sort(names.begin(), names.end());
    EXPECT_FALSE(schema["properties"][block]["additionalProperties"].get<bool>()) << block;
    return names;
  };
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(fieldsOf("camera"), sorted(kCameraFields));
  EXPECT_EQ(fieldsOf("background"), sorted(kBackgroundFields));
}

}  // namespace
}  // namespace dof::test
