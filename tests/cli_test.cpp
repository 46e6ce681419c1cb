// The dofgraph command line: exit code 2 with one message for each bad input, and no output
// file written or clobbered.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "base/text.h"
#include "image/image_io.h"
#include "render_helpers.h"
#include "run_command.h"
#include "scratch_test.h"
#include "test_paths.h"

namespace dof::test {
namespace {
namespace fs = std::filesystem;

class Cli : public ScratchTest {
 protected:
  // Runs a render that must fail with exit 2 and `message`, and leave `out` as it was.
  void expectRenderFails(const std::string& args, const std::string& message,
                         const std::string& env = "") {
    const std::string out = dir_ + "/out.png";
    std::ofstream(out) << "previous";
    const std::string size = args.find("--size") == std::string::npos ? " --size 32x32" : "";
    const CommandResult r = dofgraph("render " + args + size + " --out " + out, env);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    const std::string kept = readTextFile(out);
    EXPECT_EQ(kept, "previous") << "a failed run clobbered its output";
    for (const auto& f : fs::directory_iterator(dir_))
      EXPECT_EQ(f.path().filename().string().rfind(".tmp-", 0), std::string::npos)
          << "left " << f.path();
  }
};

// A results.csv line's fields, quoted ones unquoted (a label, the pass list).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

TEST_F(Cli, RendersAPng) {
  const std::string out = dir_ + "/sub/cubes.png";
  const CommandResult r = dofgraph("render " + graphFile("pinhole.json") +
                                   " --scene builtin:cubes --size 48x32 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + out + " (48x32)"), std::string::npos);
  std::ifstream png(out, std::ios::binary);
  std::array<unsigned char, 24> head{};
  png.read(reinterpret_cast<char*>(head.data()), 24);
  EXPECT_EQ(head[1], 'P');
  EXPECT_EQ((head[16] << 24 | head[17] << 16 | head[18] << 8 | head[19]), 48);  // IHDR width
}

TEST_F(Cli, BadGraphFiles) {
  expectRenderFails(write("bad.json", "{\"passes\": [,]}"),
                    "bad.json: malformed JSON at line 1, column 13");
  expectRenderFails(
      write("type.json",
            R"({"passes": [{"name": "f", "type": "forwrd"}], "outputs": ["f.color"]})"),
      "type.json: pass 'f': field 'type': unknown pass type 'forwrd' (did you mean 'forward'?)");
  expectRenderFails(dir_ + "/none.json", "none.json: cannot open file");
  expectRenderFails(graphFile("pinhole.json") + " --set forward.samples=99",
                    "pass 'forward': field 'samples': value 99 is outside [1, 16]");
  expectRenderFails(graphFile("pinhole.json") + " --set forward.ambient=0.2",
                    "pass 'forward': field 'ambient': no longer a pass parameter: the scene's "
                    "ambient light is the graph's background.ambient");
  expectRenderFails(graphFile("pinhole.json") + " --set background.ambient=-1",
                    "field 'background.ambient': must be >= 0");
  expectRenderFails(graphFile("pinhole.json") + " --set camera.f_number=0",
                    "field 'camera.f_number': must be > 0");
}

TEST_F(Cli, InfoNamesTheEglDevicesAndTheOneARenderTakes) {
  const CommandResult info = dofgraph("info");
  EXPECT_EQ(info.code, 0) << info.output;
  EXPECT_NE(info.output.find("  device 0: "), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("GL_RENDERER: "), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("a render takes "), std::string::npos) << info.output;
  // A render says which it took, first in its timings; a device not listed is an error.
  const CommandResult r = dofgraph("render " + graphFile("pinhole.json") +
                                   " --size 8x8 --timings --device 0 --out " + dir_ + "/d.png");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("GL_RENDERER: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("EGL device: 0"), std::string::npos) << r.output;
  expectRenderFails(graphFile("pinhole.json") + " --device 99",
                    "EGL device 99: this machine's EGL lists");
  expectRenderFails(graphFile("pinhole.json"),
                    "DOFGRAPH_EGL_DEVICE=gpu: expected an EGL device's index",
                    "DOFGRAPH_EGL_DEVICE=gpu");
}

TEST_F(Cli, TimingsShowEachPassMemoryAndStagesAndVerboseEachResource) {
  // pinhole.json at 16 samples a pixel: the forward pass' outputs (rgba16f colour, depth32f:
  // 12 B a pixel) and its internal multisampled and supersampled targets of 16² texels
  // (4 samples of 12 B, and 12 B) on an 8² image.
  const CommandResult r = dofgraph("render " + graphFile("pinhole.json") +
                                   " --size 8x8 --timings --verbose --out " + dir_ + "/t.png");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("pass timings (ms) and memory (MiB: outputs + internal):"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("0.00 + 0.01\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("forward.ms_color            rgba16f        16x16           0.01  #"),
            std::string::npos)
      << r.output;
  // The graph's memory: 768 B of outputs and 15 360 B of internal targets.
  EXPECT_NE(r.output.find("memory: 0.02 MiB in 6 GL objects for 6 resources, 0.01 MiB of it "
                          "internal to passes"),
            std::string::npos)
      << r.output;
  // Nothing of the pinhole's is sized as it runs: the estimate is what it plans, the same 16 128 B.
  EXPECT_NE(r.output.find("  estimated before the frame: 0.02 MiB (0.02 planned, 0.00 for "
                          "buffers sized as the frame runs)"),
            std::string::npos)
      << r.output;
}

TEST_F(Cli, AFrameWhoseMemoryEstimatePassesTheLimitIsRefusedBeforeAnythingIsMade) {
  const std::string graph = graphFile("ppll_dof.json") + " --scene builtin:cubes --size 256x256";
  for (const std::string& out : {dir_ + "/big.png", dir_ + "/big_%02d.png"}) {
    const std::string shot = out.find('%') != std::string::npos
                                 ? " --shot " + sourceDir() + "/shots/rack_focus.json"
                                 : "";
    const CommandResult r = dofgraph("render " + graph + shot + " --max-memory-mib 8 --out " + out);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--size 256x256: the graph's memory estimate is "), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(" for buffers sized as the frame runs), past --max-memory-mib 8.0"),
              std::string::npos)
        << r.output;
  }
  EXPECT_TRUE(fs::is_empty(dir_));
  const CommandResult fits =
      dofgraph("render " + graph + " --max-memory-mib 64 --out " + dir_ + "/fits.png");
  EXPECT_EQ(fits.code, 0) << fits.output;
  EXPECT_EQ(dofgraph("render " + graph + " --max-memory-mib -3 --out " + dir_ + "/x.png").code, 2);
}

TEST_F(Cli, AovsAndTheLensAreWrittenBesideTheRender) {
  // A 2 m square 3 m straight ahead (tests/fuzz/corpus/gltf/indexed_quad.gltf), focus 2 m, f/2,
  // 50 mm on 36 mm: depth 3 m at the centre, the sky past the square's corners at +inf;
  // CoC A·f·|Z−Zf| / (Z·Zf) = 25 mm · 50 mm · 1 m / (3 m · 2 m) = 0.208 mm, × 64 px / 36 mm
  // = 0.3704 px; disparity 1/3 per metre, 0 for the sky.
  const std::string out = dir_ + "/quad.png";
  const CommandResult r = dofgraph(
      "render " + graphFile("pinhole.json") + " --scene " + sourceDir() +
      "/tests/fuzz/corpus/gltf/indexed_quad.gltf --size 64x48 --set camera.position=[0,0,0] "
      "--set camera.target=[0,0,-1] --set camera.focus_distance_m=2 --set camera.f_number=2 "
      "--aov depth,coc,disparity,allfocus --lens-json " +
      dir_ + "/quad.json --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const ImageF depth = readImage(dir_ + "/quad.depth.exr");
  const ImageF coc = readImage(dir_ + "/quad.coc.exr");
  const ImageF disparity = readImage(dir_ + "/quad.disparity.exr");
  EXPECT_FLOAT_EQ(depth.at(32, 24)[0], 3.0f);
  EXPECT_TRUE(std::isinf(depth.at(0, 0)[0])) << depth.at(0, 0)[0];
  EXPECT_NEAR(coc.at(32, 24)[0], 0.025 * 0.05 * 1.0 / (3.0 * 2.0) * 64.0 / 0.036, 1e-5);
  EXPECT_FLOAT_EQ(disparity.at(32, 24)[0], 1.0f / 3.0f);
  EXPECT_EQ(disparity.at(0, 0)[0], 0.0f);
  // The all-in-focus image is the pinhole graph's own picture (16 samples a pixel).
  const ImageF allfocus = readImage(dir_ + "/quad.allfocus.exr");
  const CommandResult same =
      dofgraph("render " + graphFile("pinhole.json") + " --scene " + sourceDir() +
               "/tests/fuzz/corpus/gltf/indexed_quad.gltf --size 64x48 "
               "--set camera.position=[0,0,0] --set camera.target=[0,0,-1] "
               "--set camera.focus_distance_m=2 --set camera.f_number=2 "
               "--out " +
               dir_ + "/pinhole.exr");
  ASSERT_EQ(same.code, 0) << same.output;
  EXPECT_EQ(allfocus.rgba, readImage(dir_ + "/pinhole.exr").rgba);
  const nlohmann::json lens = nlohmann::json::parse(readTextFile(dir_ + "/quad.json"));
  EXPECT_EQ(lens["aperture_diameter_mm"], 25.0);
  EXPECT_EQ(lens["focus_distance_m"], 2.0);
  EXPECT_EQ(lens["width_px"], 64);
  EXPECT_EQ(lens["coc_model"], "physical");
  EXPECT_EQ(lens["target"], nlohmann::json::array({0.0, 0.0, -1.0}));
  // A name it does not know: exit 2, nothing written.
  expectRenderFails(graphFile("pinhole.json") + " --aov depth,dpth",
                    "--aov: unknown AOV 'dpth' (did you mean 'depth'?)");
  EXPECT_FALSE(fs::exists(dir_ + "/out.depth.exr"));
  expectRenderFails(graphFile("pinhole.json") + " --lens-json " + dir_ + "/lens.txt",
                    "lens.txt: the file must end in .json");
}

TEST_F(Cli, ADatasetSpecIsCheckedBeforeAnythingIsWritten) {
  auto fails = [&](const std::string& spec, const std::string& message,
                   const std::string& more = "") {
    const std::string out = dir_ + "/never";
    const CommandResult r =
        dofgraph("dataset " + write("spec.json", spec) + " --out-dir " + out + more);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "a failed run wrote " << out;
  };
  const std::string scenes = R"("scenes": [{"name": "c", "scene": "builtin:cubes"}])";
  fails("{" + scenes + R"(, "sweep": {"focus": [1]}})",
        "spec.json: field 'sweep.focus': unknown field; known: focus_distance_m, disparity");
  fails("{" + scenes + R"(, "sweep": {"focus_distance_m": [1], "disparity": [1]}})",
        "field 'sweep.disparity': give focus_distance_m or disparity, not both");
  fails("{" + scenes + R"(, "sweep": {"f_number": [2, -1]}})",
        "field 'sweep.f_number': expected a number > 0, got -1");
  fails("{" + scenes + R"(, "draws": 4})", "field 'seed': draws need a seed");
  fails("{" + scenes + R"(, "draws": 4, "seed": 1, "sweep": {"f_number": [1, 2, 3]}})",
        "field 'sweep.f_number': with draws, expected a range [low, high]");
  fails(R"({"scenes": [{"name": "a b", "scene": "builtin:cubes"}]})",
        "field 'scenes[0].name': 'a b': letters, digits, '_' and '-' only");
  fails(R"({"scenes": [{"name": "n", "scene": "builtin:nope"}]})",
        "builtin:nope: no such built-in scene");
  fails("{" + scenes + R"(, "aovs": ["depht"]})", "unknown AOV 'depht' (did you mean 'depth'?)");
  fails("{" + scenes + "}", "--shard 2/2: expected 0 <= I < N", " --shard 2/2");
}

TEST_F(Cli, ADatasetsDrawsAreTheSameWhateverTheShards) {
  // Five draws of a seed: focus uniform in disparity between 1 and 4 m, f/1.4 to f/2.8, 5 to 7
  // blades; the manifest every shard writes lists them all, the same for any shard count.
  const std::string spec = write("draws.json", R"({"size": [16, 16], "aovs": [],
      "set": ["accumulation.samples=4"], "draws": 5, "seed": 7,
      "scenes": [{"name": "c", "scene": "builtin:cubes"}],
      "sweep": {"focus_distance_m": [1, 4], "f_number": [1.4, 2.8], "aperture_blades": [5, 7]}})");
  const CommandResult a = dofgraph("dataset " + spec + " --out-dir " + dir_ + "/a --shard 0/2");
  const CommandResult b = dofgraph("dataset " + spec + " --out-dir " + dir_ + "/b --shard 2/3");
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string manifest = readTextFile(dir_ + "/a/manifest.csv");
  EXPECT_EQ(manifest, readTextFile(dir_ + "/b/manifest.csv"));
  std::istringstream rows(manifest);
  std::string row;
  std::getline(rows, row);
  EXPECT_EQ(row, "index,folder,scene,focus_distance_m,f_number,focal_length_mm,aperture_blades");
  int n = 0;
  std::set<double> distinct;
  for (; std::getline(rows, row); ++n) {
    std::vector<std::string> f;
    std::istringstream cells(row);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 7u) << row;
    const double z = std::stod(f[3]), fNumber = std::stod(f[4]);
    const int blades = std::stoi(f[6]);
    EXPECT_GE(z, 1.0) << row;
    EXPECT_LE(z, 4.0) << row;
    EXPECT_GE(fNumber, 1.4) << row;
    EXPECT_LE(fNumber, 2.8) << row;
    EXPECT_TRUE(blades >= 5 && blades <= 7) << row;
    distinct.insert(z);
  }
  EXPECT_EQ(n, 5);
  EXPECT_EQ(distinct.size(), 5u);
  // Shard 0 of 2 rendered samples 0, 2 and 4; shard 2 of 3, sample 2.
  for (int i : {0, 2, 4}) EXPECT_TRUE(fs::exists(dir_ + "/a/c_0000" + std::to_string(i)));
  EXPECT_FALSE(fs::exists(dir_ + "/a/c_00001"));
  EXPECT_TRUE(fs::exists(dir_ + "/b/c_00002/image.exr"));
  EXPECT_FALSE(fs::exists(dir_ + "/b/c_00000"));
}

TEST_F(Cli, AShotsFramesAreSingleRendersOfTheirCameras) {
  // f/2 to f/4 and 5 m to 4 m from the origin over three frames at 2 fps, linear: frame 1 is
  // f/3 at z = 4.5. The accumulation graph at 8 lens samples is the same bit for bit run to run.
  const std::string shotFile = write("three.json", R"({"fps": 2, "frames": 3,
      "interpolation": "linear",
      "keys": [{"t": 0, "f_number": 2, "position": [0, 0, 5]},
               {"t": 1, "f_number": 4, "position": [0, 0, 4]}]})");
  const std::string graph = graphFile("accumulation.json") +
                            " --scene builtin:cubes --size 32x24 --set accumulation.samples=8 "
                            "--set camera.target=[0,0,0] --set camera.focus_distance_m=4";
  const CommandResult shot =
      dofgraph("render " + graph + " --shot " + shotFile + " --out " + dir_ + "/f_%02d.exr");
  ASSERT_EQ(shot.code, 0) << shot.output;
  const std::vector<std::string> cameras = {
      "--set camera.f_number=2 --set camera.position=[0,0,5]",
      "--set camera.f_number=3 --set camera.position=[0,0,4.5]",
      "--set camera.f_number=4 --set camera.position=[0,0,4]"};
  for (int k = 0; k < 3; ++k) {
    const std::string single = dir_ + "/single.exr";
    const CommandResult r =
        dofgraph("render " + graph + " " + cameras[size_t(k)] + " --out " + single);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(readImage(dir_ + "/f_0" + std::to_string(k) + ".exr").rgba, readImage(single).rgba)
        << "frame " << k;
  }
  EXPECT_NE(readImage(dir_ + "/f_00.exr").rgba, readImage(dir_ + "/f_02.exr").rgba);
  // The default graph too, the pool sized from the frame before: the same as a single render
  // but for the order in which the pyramid's float atomics add a block's sources and the
  // sources kept apart are listed (llvmpipe's threads, under load, take them in any order): a
  // few ulps of the half-float sums, 2^-11 of the value each.
  const std::string ppll = graphFile("ppll_dof.json") +
                           " --scene builtin:cubes --size 48x32 --set camera.target=[0,0,0] "
                           "--set camera.focus_distance_m=4";
  ASSERT_EQ(
      dofgraph("render " + ppll + " --shot " + shotFile + " --out " + dir_ + "/p_%d.exr").code, 0);
  for (int k = 0; k < 3; ++k) {
    const std::string single = dir_ + "/single.exr";
    ASSERT_EQ(dofgraph("render " + ppll + " " + cameras[size_t(k)] + " --out " + single).code, 0);
    EXPECT_LE(
        maxAbsDifference(readImage(dir_ + "/p_" + std::to_string(k) + ".exr"), readImage(single)),
        2e-3)
        << "frame " << k;
  }
  // A range: frames 1 and 2 only, numbered as in the whole shot.
  const CommandResult range = dofgraph("render " + graph + " --shot " + shotFile +
                                       " --frames 1:3 --out " + dir_ + "/r_%d.png");
  ASSERT_EQ(range.code, 0) << range.output;
  EXPECT_FALSE(fs::exists(dir_ + "/r_0.png"));
  EXPECT_TRUE(fs::exists(dir_ + "/r_1.png") && fs::exists(dir_ + "/r_2.png"));
  // A video: H.264 at the shot's rate, every frame.
  const CommandResult video =
      dofgraph("render " + graph + " --shot " + shotFile + " --out " + dir_ + "/three.mp4");
  ASSERT_EQ(video.code, 0) << video.output;
  const CommandResult probe = runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,nb_read_frames,r_frame_rate -of csv=p=0 " +
      dir_ + "/three.mp4");
  EXPECT_EQ(probe.output, "h264,2/1,3\n");
  for (const auto& f : fs::directory_iterator(dir_))
    EXPECT_EQ(f.path().filename().string().rfind(".frames-", 0), std::string::npos)
        << "left " << f.path();
  // Mistakes: exit 2, no frame written.
  auto fails = [&](const std::string& args, const std::string& message) {
    const CommandResult r = dofgraph("render " + graph + " " + args);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ + "/bad_0.png"));
  };
  fails("--shot " + shotFile + " --frames 2:9 --out " + dir_ + "/bad_%d.png",
        "--frames 2:9: the shot has frames 0 to 2");
  fails("--shot " + shotFile + " --out " + dir_ + "/bad.png",
        "a shot's frames need one frame number in the name");
  fails("--shot " + write("bad.json", R"({"frames": 2, "keys": [{"t": 0, "fnumber": 2}]})") +
            " --out " + dir_ + "/bad_%d.png",
        "bad.json: field 'keys[0].fnumber': not a field a key may set");
  fails("--frames 0:1 --out " + dir_ + "/bad_0.png", "--frames 0:1: a frame range is a shot's");
}

TEST_F(Cli, BadScenes) {
  expectRenderFails(graphFile("pinhole.json") + " --scene " + dir_ + "/missing.gltf",
                    "missing.gltf: scene file not found");
  expectRenderFails(graphFile("pinhole.json") + " --scene " + write("broken.gltf", "{\"asset\": 3"),
                    "broken.gltf: cannot load glTF");
  expectRenderFails(graphFile("pinhole.json") + " --scene builtin:nope",
                    "builtin:nope: no such built-in scene");
  // A base-colour image that is not there: exit 2 and the image named, not a white model.
  const std::string corpus = sourceDir() + "/tests/fuzz/corpus/gltf/";
  expectRenderFails(graphFile("pinhole.json") + " --scene " +
                        write("textured.gltf", readTextFile(corpus + "missing_image.gltf")),
                    "textured.gltf: image 0 (uri \"missing.png\") could not be read or decoded");
  expectRenderFails(graphFile("pinhole.json") + " --scene " +
                        write("huge.gltf", readTextFile(corpus + "huge_accessor_count.gltf")),
                    "huge.gltf: accessor 0 (POSITION of mesh 0 primitive 0): count 1000000000");
}

TEST_F(Cli, WhatWasLoadedAndTheCameraARenderWouldUse) {
  const std::string corpus = sourceDir() + "/tests/fuzz/corpus/gltf/";
  const CommandResult r =
      dofgraph("render " + graphFile("pinhole.json") + " --scene " + corpus +
               "blend_transmission_transform.gltf --size 16x16 --verbose --out " + dir_ + "/g.png");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* line :
       {"meshes 1, triangles 1, vertices 3",
        "materials 2 (opaque 1, mask 0, blend 1, transmissive 1)", "textures 1, images 1",
        "lights 1 (directional 1, point 0, spot 0; a key light: the file has none)", "cameras 0",
        "extensions approximated: KHR_materials_transmission",
        "warning: " /* the approximation, said once */})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  const CommandResult lens =
      dofgraph("lens --scene " + corpus + "camera_5cm_from_model.gltf --width 128");
  ASSERT_EQ(lens.code, 0) << lens.output;
  EXPECT_NE(lens.output.find("(its camera 0)"), std::string::npos) << lens.output;
  EXPECT_NE(lens.output.find("focal length        88.7968 mm"), std::string::npos) << lens.output;
  EXPECT_NE(lens.output.find("focus distance      0.05 m"), std::string::npos) << lens.output;
  const CommandResult set = dofgraph("lens --scene " + corpus +
                                     "camera_5cm_from_model.gltf --set camera.focal_length_mm=35");
  EXPECT_NE(set.output.find("focal length        35 mm"), std::string::npos) << set.output;
}

TEST_F(Cli, BadCommandLine) {
  expectRenderFails(graphFile("pinhole.json") + " --size 0x10", "--size 0x10: a size of zero");
  expectRenderFails(graphFile("pinhole.json") + " --size 99999x64", "is outside 1..");
  expectRenderFails(graphFile("pinhole.json") + " --size big", "--size big: expected WxH");
  expectRenderFails(graphFile("pinhole.json") + " --set nothing", "expected PASS.PARAM=VALUE");
  const CommandResult r =
      dofgraph("render " + graphFile("pinhole.json") + " --out " + dir_ + "/x.tiff");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("must end in .png, .exr or .pfm"), std::string::npos) << r.output;
  EXPECT_EQ(dofgraph("render --bogus").code, 2);
  EXPECT_EQ(dofgraph("").code, 2);
}

TEST_F(Cli, ViewChecksItsInputBeforeOpeningAWindow) {
  // No display is needed to refuse these: they are checked first, and exit 2.
  const std::string noDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";
  const std::string events = write("ev.txt", "wait 1\nclick left 3\n");
  CommandResult r =
      dofgraph("view " + graphFile("pinhole.json") + " --events " + events, noDisplay);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("ev.txt:2: expected a pixel y"), std::string::npos) << r.output;
  r = dofgraph("view " + graphFile("pinhole.json") + " --events " + dir_ + "/none.txt", noDisplay);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("none.txt: cannot read the events file"), std::string::npos);
  r = dofgraph("view " + graphFile("pinhole.json") + " --screenshot " + dir_ + "/x.jpg", noDisplay);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("x.jpg: the screenshot is a .png"), std::string::npos) << r.output;
  r = dofgraph("view " + graphFile("pinhole.json") + " --frames -1", noDisplay);
  EXPECT_EQ(r.code, 2);
  // Without a display: one line saying so, exit 1.
  r = dofgraph("view " + graphFile("pinhole.json") + " --frames 1", noDisplay);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("dofgraph: view needs a display"), std::string::npos) << r.output;
  // The controls are in --help.
  r = dofgraph("view --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("right click, F      focus at the depth under the cursor"),
            std::string::npos)
      << r.output;
}

TEST_F(Cli, ShaderCompileErrorNamesFileAndLine) {
  const std::string shaders = dir_ + "/shaders";
  fs::copy(sourceDir() + "/shaders", shaders, fs::copy_options::recursive);
  const std::string text = readTextFile(shaders + "/forward/shade.frag");
  // Line 15 of forward/shade.frag becomes a type error.
  std::vector<std::string> lines;
  std::istringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  lines.insert(lines.begin() + 14, "  float broken = vec3(1.0);");
  std::ofstream outFile(shaders + "/forward/shade.frag");
  for (const auto& l : lines) outFile << l << "\n";
  outFile.close();
  expectRenderFails(graphFile("pinhole.json"),
                    "shaders/forward/shade.frag:15:", "DOFGRAPH_SHADER_DIR=" + shaders);
}

TEST_F(Cli, ValidateDotPassesLens) {
  const CommandResult v = dofgraph("validate " + graphFile("pinhole.json"));
  EXPECT_EQ(v.code, 0) << v.output;
  EXPECT_NE(v.output.find(": ok (1 passes, 1 live"), std::string::npos) << v.output;

  const std::string culled = write("culled.json", R"({"passes": [
      {"name": "shown", "type": "forward"}, {"name": "unused", "type": "forward"}],
      "outputs": ["shown.color"]})");
  const CommandResult d = dofgraph("dot " + culled);
  EXPECT_EQ(d.code, 0) << d.output;
  EXPECT_NE(d.output.find("\"unused\" [label=\"unused\\n(forward)\", fillcolor=\"#dddddd\""),
            std::string::npos)
      << d.output;

  const CommandResult p = dofgraph("passes");
  EXPECT_EQ(p.code, 0);
  EXPECT_NE(p.output.find("forward: pinhole render"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("supersample"), std::string::npos);
  EXPECT_NE(p.output.find("out depth"), std::string::npos) << p.output;

  const CommandResult l = dofgraph(
      "lens --set camera.focal_length_mm=50 --set camera.f_number=2 --set "
      "camera.focus_distance_m=5 --set camera.overscan_px=auto --width 1000 --depth 10");
  EXPECT_EQ(l.code, 0) << l.output;
  EXPECT_NE(l.output.find("hyperfocal distance 34.7722 m"), std::string::npos) << l.output;
  // The sky's CoC of 6.94 px reaches 3 px past the edge: 4, even.
  EXPECT_NE(l.output.find("overscan            4 px each side"), std::string::npos) << l.output;
  EXPECT_NE(l.output.find("coc at 10 m  3.47222 px"), std::string::npos) << l.output;

  // The linear model prints its distances and its largest CoC; the CoC in front is negative.
  const CommandResult linear = dofgraph(
      "lens --set camera.coc_model=linear --set camera.near_blur_end_m=1 --set "
      "camera.near_blur_start_m=3 --set camera.far_blur_start_m=6 --set camera.far_blur_end_m=10 "
      "--width 1000 --depth 2 7");
  EXPECT_EQ(linear.code, 0) << linear.output;
  EXPECT_NE(linear.output.find("coc model           linear"), std::string::npos) << linear.output;
  EXPECT_NE(linear.output.find("largest coc         25 px (2.5 % of the width)"), std::string::npos)
      << linear.output;
  EXPECT_NE(linear.output.find("coc at 2 m  -12.5 px"), std::string::npos) << linear.output;
  EXPECT_NE(linear.output.find("coc at 7 m  6.25 px"), std::string::npos) << linear.output;
  EXPECT_EQ(linear.output.find("hyperfocal"), std::string::npos) << linear.output;

  // The accumulation buffer has no lens for it: one message naming the pass and the field.
  const CommandResult accumulated =
      dofgraph("render " + graphFile("accumulation.json") +
               " --size 16x16 --set camera.coc_model=linear --out " + dir_ + "/linear.png");
  EXPECT_EQ(accumulated.code, 2) << accumulated.output;
  EXPECT_NE(accumulated.output.find("pass 'accumulation': camera.coc_model: \"linear\""),
            std::string::npos)
      << accumulated.output;
  EXPECT_FALSE(fs::exists(dir_ + "/linear.png"));
}

}  // namespace
}  // namespace dof::test

namespace dof::test {
namespace {

TEST_F(Cli, CompareAndBench) {
  const std::string a = dir_ + "/a.pfm", b = dir_ + "/b.pfm";
  ASSERT_EQ(dofgraph("render " + graphFile("pinhole.json") + " --size 32x32 --out " + a).code, 0);
  ASSERT_EQ(dofgraph("render " + graphFile("pinhole.json") +
                     " --size 32x32 --set camera.exposure_ev=1 --out " + b)
                .code,
            0);
  const CommandResult same = dofgraph("compare " + a + " " + a);
  EXPECT_EQ(same.code, 0);
  EXPECT_NE(same.output.find("psnr=inf ssim=1 mae=0 max=0"), std::string::npos) << same.output;
  const CommandResult diff =
      dofgraph("compare " + a + " " + b + " --heatmap " + dir_ + "/heat.png");
  EXPECT_EQ(diff.code, 0) << diff.output;
  EXPECT_NE(diff.output.find("psnr="), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(dir_ + "/heat.png"));
  EXPECT_EQ(dofgraph("compare " + a + " " + dir_ + "/none.pfm").code, 2);

  // A tiny bench: its reference is cached, and a configuration equal to it (its seed said)
  // measures inf dB. Its third scene is a shot of three frames: the camera moved sideways.
  write("sideways.json", R"({"fps": 2, "frames": 3, "interpolation": "linear",
      "keys": [{"t": 0, "position": [0, 0.3, 6], "target": [0, -0.45, -4]},
               {"t": 1, "position": [0.05, 0.3, 6], "target": [0.05, -0.45, -4]}]})");
  const std::string bench = write("tiny.json", R"({"name": "tiny", "size": [32, 32], "repeats": 1,
    "reference": {"method": "accumulation", "label": "N=16", "graph": ")" +
                                                   graphFile("accumulation.json") +
                                                   R"(", "set": ["accumulation.samples=16"]},
    "scenes": [{"name": "cubes", "scene": "builtin:cubes", "set": ["camera.f_number=0.25"],
                "resolution_sweep": "cubes sizes"},
               {"name": "sharp", "scene": "builtin:cubes", "set": ["camera.f_number=16"]},
               {"name": "moving", "scene": "builtin:cubes", "shot": "sideways.json",
                "set": ["camera.f_number=0.25"]},
               {"name": "cubes 16", "scene": "builtin:cubes", "set": ["camera.f_number=0.25"],
                "size": [16, 16], "resolution_sweep": "cubes sizes"}],
    "configs": [{"method": "ppll", "label": "K=2", "graph": ")" +
                                                   graphFile("ppll_dof.json") + R"("},
                {"method": "accumulation", "label": "N=16", "graph": ")" +
                                                   graphFile("accumulation.json") +
                                                   R"(", "set": ["accumulation.samples=16",
                                                                 "accumulation.seed=0"]}]})");
  const std::string out = dir_ + "/bench", cache = dir_ + "/cache";
  const CommandResult run = dofgraph("bench " + bench + " --out-dir " + out + " --cache " + cache);
  ASSERT_EQ(run.code, 0) << run.output;
  for (const char* f : {"results.md", "results.csv", "plot_cubes.png"})
    EXPECT_TRUE(fs::is_regular_file(out + "/" + f)) << f;
  // Each scene's reference and the same with another seed, which measures the reference's own
  // noise, each with the list of the shaders it read; the shot's a frame at a time.
  int images = 0, lists = 0;
  for (const auto& f : fs::directory_iterator(cache)) {
    images += f.path().extension() == ".exr";
    lists += f.path().extension() == ".shaders";
  }
  EXPECT_EQ(images, 6 + 2 * 3);
  EXPECT_EQ(lists, 8);
  const size_t noise = run.output.find("cubes: reference noise (seed 0 against seed 1): psnr=");
  ASSERT_NE(noise, std::string::npos) << run.output;
  const double noisePsnr = std::stod(run.output.substr(run.output.find("psnr=", noise) + 5));
  EXPECT_GT(noisePsnr, 15.0) << "16 samples of one scene, two seeds";
  EXPECT_LT(noisePsnr, 60.0) << "two seeds give two sample sets";
  std::ifstream csv(out + "/results.csv");
  std::string header, ppll, acc;
  std::getline(csv, header);
  std::getline(csv, ppll);
  std::getline(csv, acc);
  EXPECT_EQ(header.rfind("scene,method,label,median_ms,min_ms,max_ms,memory_bytes,psnr_db,ssim", 0),
            0u);
  EXPECT_EQ(ppll.rfind("cubes,ppll,\"K=2\",", 0), 0u) << ppll;
  EXPECT_NE(acc.find(",inf,1,0,0,"), std::string::npos) << acc;
  const std::vector<std::string> columns = csvFields(header);
  ASSERT_EQ(columns.size(), 20u) << header;
  EXPECT_EQ(join({columns.begin() + 12, columns.end()}, ","),
            "reference_seed_psnr_db,largest_coc_px,frames,worst_frame_psnr_db,temporal_psnr_db,"
            "reference_temporal_psnr_db,width,height");
  const std::vector<std::string> ppllFields = csvFields(ppll), accFields = csvFields(acc);
  EXPECT_NEAR(std::stod(accFields[12]), noisePsnr, 0.01 * noisePsnr);
  // The scene's largest CoC, as ppll_sort reported it, on every line of the scene; a still has
  // no shot's columns.
  const double largest = std::stod(ppllFields[13]);
  EXPECT_GT(largest, 1.0);
  EXPECT_EQ(std::stod(accFields[13]), largest);
  EXPECT_EQ(join({accFields.begin() + 14, accFields.end()}, ","), ",,,,32,32") << acc;
  // At f/16 on 32² no pixel is blurred by a pixel: nothing is splatted, and the page says so.
  std::string sharpPpll, sharpAcc, movingPpll, movingAcc;
  std::getline(csv, sharpPpll);
  std::getline(csv, sharpAcc);
  EXPECT_EQ(sharpPpll.rfind("sharp,ppll,", 0), 0u) << sharpPpll;
  EXPECT_EQ(csvFields(sharpPpll)[13], "0") << sharpPpll;
  // The shot: three frames; the reference's own configuration is the reference in every frame
  // and changes as it does (inf dB, worst frame too), the splat does not; the reference's
  // temporal figure against its other seed is finite and the same on every line.
  std::getline(csv, movingPpll);
  std::getline(csv, movingAcc);
  const std::vector<std::string> mp = csvFields(movingPpll), ma = csvFields(movingAcc);
  ASSERT_EQ(mp.size(), 20u) << movingPpll;
  ASSERT_EQ(ma.size(), 20u) << movingAcc;
  EXPECT_EQ(mp[0] + "," + mp[1] + "," + ma[1], "moving,ppll,accumulation");
  EXPECT_EQ(mp[14], "3");
  EXPECT_EQ(ma[7] + "," + ma[15] + "," + ma[16], "inf,inf,inf") << movingAcc;
  const double worst = std::stod(mp[15]), temporal = std::stod(mp[16]), floor = std::stod(mp[17]);
  EXPECT_GT(worst, 10.0);
  EXPECT_LE(worst, std::stod(mp[7])) << "the worst frame is no better than all of them";
  EXPECT_GT(temporal, 10.0);
  EXPECT_LT(temporal, 80.0);
  EXPECT_GT(floor, 10.0);
  EXPECT_LT(floor, 80.0) << "two seeds give two sample sets";
  EXPECT_EQ(ma[17], mp[17]);
  // The scene of its own size: 16², on the resolution sweep's plots and table with the 32² one.
  std::string smallPpll;
  std::getline(csv, smallPpll);
  const std::vector<std::string> sp = csvFields(smallPpll);
  ASSERT_EQ(sp.size(), 20u) << smallPpll;
  EXPECT_EQ(sp[0] + " " + sp[18] + "x" + sp[19], "cubes 16 16x16");
  std::ostringstream page;
  page << std::ifstream(out + "/results.md").rdbuf();
  char cubesCoc[64];
  std::snprintf(cubesCoc, sizeof cubesCoc, "Largest CoC: %.1f px.", largest);
  EXPECT_NE(page.str().find(cubesCoc), std::string::npos) << page.str();
  EXPECT_NE(page.str().find("Largest CoC: nothing splatted (every pixel resolved in place)."),
            std::string::npos)
      << page.str();
  EXPECT_NE(page.str().find("| worst frame dB | temporal dB |"), std::string::npos) << page.str();
  EXPECT_TRUE(fs::is_regular_file(out + "/temporal_moving.png"));
  EXPECT_NE(page.str().find("## Resolution: cubes sizes"), std::string::npos) << page.str();
  EXPECT_NE(page.str().find("| ppll K=2 | 16x16 to 32x32 | "), std::string::npos) << page.str();
  for (const char* plot :
       {"/resolution_cubes_sizes_time.png", "/resolution_cubes_sizes_memory.png"})
    EXPECT_TRUE(fs::is_regular_file(out + plot)) << plot;
  // Named no seed, an accumulation configuration takes a sample set of its own (seed 2): one of
  // the reference's, whose first samples are the reference's own, scored inf here.
  const std::string ownSet =
      write("own_set.json", R"({"name": "own", "size": [32, 32], "repeats": 1,
    "reference": {"method": "accumulation", "label": "N=16", "graph": ")" +
                                graphFile("accumulation.json") +
                                R"(", "set": ["accumulation.samples=16"]},
    "scenes": [{"name": "cubes", "scene": "builtin:cubes", "set": ["camera.f_number=0.25"]}],
    "configs": [{"method": "accumulation", "label": "N=16", "graph": ")" +
                                graphFile("accumulation.json") +
                                R"(", "set": ["accumulation.samples=16"]}]})");
  const CommandResult own =
      dofgraph("bench " + ownSet + " --out-dir " + dir_ + "/own --cache " + cache);
  ASSERT_EQ(own.code, 0) << own.output;
  std::ifstream ownCsv(dir_ + "/own/results.csv");
  std::string ownLine;
  std::getline(ownCsv, ownLine);
  std::getline(ownCsv, ownLine);
  const double ownPsnr = std::stod(csvFields(ownLine)[7]);
  EXPECT_LT(ownPsnr, 60.0) << ownLine;
  EXPECT_NEAR(ownPsnr, noisePsnr, 3.0) << "another set of 16, as the noise's seed 1 is";
  const CommandResult bad = dofgraph("bench " + write("bad.json", R"({"scenes": []})"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("bad.json: field 'reference': missing"), std::string::npos)
      << bad.output;
  // A shot of one frame has no changes to measure: the bench stops before its first render.
  write("still.json", R"({"frames": 1, "keys": [{"t": 0, "f_number": 2}]})");
  const CommandResult still = dofgraph(
      "bench " +
      write("still_bench.json", R"({"reference": {"method": "a", "label": "b", "graph": ")" +
                                    graphFile("accumulation.json") + R"("},
        "scenes": [{"scene": "builtin:cubes", "shot": "still.json"}],
        "configs": [{"method": "a", "label": "b", "graph": ")" +
                                    graphFile("accumulation.json") + R"("}]})") +
      " --out-dir " + dir_ + "/still_out");
  EXPECT_EQ(still.code, 2);
  EXPECT_NE(still.output.find("still_bench.json: field 'scenes[0]"), std::string::npos)
      << still.output;
  EXPECT_NE(still.output.find("still.json has one frame: a temporal figure needs two"),
            std::string::npos)
      << still.output;
  EXPECT_FALSE(fs::exists(dir_ + "/still_out"));
}

TEST_F(Cli, ABenchInRoundsTimesItsConfigurationsInTurnAndSaysSo) {
  // "rounds": 2 times each configuration's 3 frames as one, then two, of every configuration in
  // turn (all the scene's renderers held): the same pictures measured as one round gives, and
  // the page says how they were timed. Rounds of none are refused, the field named.
  auto benchFile = [&](const std::string& name, const std::string& rounds) {
    return write(name, R"({"name": ")" + name + R"(", "size": [32, 32], "repeats": 3,)" + rounds +
                           R"("reference": {"method": "accumulation", "label": "N=4", "graph": ")" +
                           graphFile("accumulation.json") +
                           R"(", "set": ["accumulation.samples=4"]},
      "scenes": [{"name": "cubes", "scene": "builtin:cubes", "set": ["camera.f_number=0.5"]}],
      "configs": [{"method": "pinhole", "label": "pinhole", "graph": ")" +
                           graphFile("pinhole.json") +
                           R"("}, {"method": "ppll", "label": "default", "graph": ")" +
                           graphFile("ppll_dof.json") + R"("}]})");
  };
  const std::string cache = " --cache " + dir_ + "/cache";
  auto psnrs = [&](const std::string& out) {
    std::ifstream csv(out + "/results.csv");
    std::string line;
    std::getline(csv, line);
    std::vector<double> found;
    while (std::getline(csv, line)) {
      const std::vector<std::string> f = csvFields(line);
      EXPECT_LE(std::stod(f[4]), std::stod(f[3])) << line;  // min, median, max
      EXPECT_LE(std::stod(f[3]), std::stod(f[5])) << line;
      found.push_back(std::stod(f[7]));
    }
    return found;
  };
  const std::string one = dir_ + "/one", two = dir_ + "/two";
  ASSERT_EQ(dofgraph("bench " + benchFile("one.json", "") + " --out-dir " + one + cache).code, 0);
  const CommandResult inRounds =
      dofgraph("bench " + benchFile("two.json", R"("rounds": 2,)") + " --out-dir " + two + cache);
  ASSERT_EQ(inRounds.code, 0) << inRounds.output;
  const std::vector<double> a = psnrs(one), b = psnrs(two);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 0.01) << i;
  EXPECT_NE(readTextFile(two + "/results.md")
                .find("median of 3 frames after a warm-up, timed in 2 rounds of every "
                      "configuration of a scene in turn"),
            std::string::npos);
  EXPECT_EQ(readTextFile(one + "/results.md").find("rounds"), std::string::npos);
  const std::string none = benchFile("none.json", R"("rounds": 0,)");
  const CommandResult refused = dofgraph("bench " + none + " --out-dir " + dir_ + "/none" + cache);
  EXPECT_NE(refused.code, 0);
  EXPECT_NE(refused.output.find(none), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("rounds"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("at least 1"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(dir_ + "/none"));
}

TEST_F(Cli, BenchReferencesOutliveEditsToShadersTheyDoNotRead) {
  // A copy of the shaders, which the test edits.
  const std::string shaders = dir_ + "/shaders", cache = dir_ + "/cache";
  fs::copy(sourceDir() + "/shaders", shaders, fs::copy_options::recursive);
  const std::string env = "DOFGRAPH_SHADER_DIR=" + shaders;
  const std::string bench = write("cache.json", R"({"name": "cache", "size": [32, 32], "repeats": 1,
    "reference": {"method": "accumulation", "label": "N=4", "graph": ")" +
                                                    graphFile("accumulation.json") +
                                                    R"(", "set": ["accumulation.samples=4"]},
    "scenes": [{"name": "cubes", "scene": "builtin:cubes", "set": ["camera.f_number=0.5"]}],
    "configs": [{"method": "ppll", "label": "default", "graph": ")" +
                                                    graphFile("ppll_dof.json") + R"("}]})");
  const std::string args = "bench " + bench + " --out-dir " + dir_ + "/out --cache " + cache;
  // When each cached reference was written.
  auto written = [&] {
    std::map<std::string, fs::file_time_type> at;
    for (const auto& f : fs::directory_iterator(cache))
      if (f.path().extension() == ".exr") at[f.path().string()] = fs::last_write_time(f);
    return at;
  };
  ASSERT_EQ(dofgraph(args, env).code, 0);
  const auto first = written();
  ASSERT_EQ(first.size(), 2u);  // the reference and the same with another seed
  // Beside each, the shaders it read, by their names in the shader folder.
  const std::string list =
      readTextFile(fs::path(first.begin()->first).replace_extension(".shaders").string());
  EXPECT_NE(list.find(" accumulation/accumulate.frag\n"), std::string::npos) << list;
  EXPECT_EQ(list.find(dir_), std::string::npos) << list;
  EXPECT_EQ(list.find("splat/"), std::string::npos) << list;
  // The DOF method's shader edited: the references stay.
  std::ofstream(shaders + "/splat/sprite.frag", std::ios::app) << "// edited\n";
  ASSERT_EQ(dofgraph(args, env).code, 0);
  EXPECT_EQ(written(), first);
  // One the accumulation buffer reads edited: both are rendered again.
  std::ofstream(shaders + "/accumulation/accumulate.frag", std::ios::app) << "// edited\n";
  ASSERT_EQ(dofgraph(args, env).code, 0);
  const auto again = written();
  ASSERT_EQ(again.size(), 2u);
  for (const auto& [file, at] : first) EXPECT_NE(again.at(file), at) << file;
}

}  // namespace
}  // namespace dof::test
