// The Python module: one graph on one scene compiled once, rendered as often as asked with the
// camera changed in between, its outputs as NumPy arrays. Errors a user makes raise
// dofgraph.InputError with the message the command line prints; the GIL is released while a
// frame renders.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "base/error.h"
#include "base/text.h"
#include "gl/context.h"
#include "graph/aovs.h"
#include "graph/renderer.h"
#include "image/image_io.h"
#include "image/metrics.h"
#include "lens/lens_summary.h"

namespace py = pybind11;

namespace dof::python {
namespace {

// One GL context for the interpreter, made on first use. GL work from any thread takes its
// turn: the context made current on that thread for it, and let go after.
std::mutex& glMutex() {
  static std::mutex m;
  return m;
}
const GlContext& glContext() {
  static std::unique_ptr<GlContext> context = [] {
    auto made = createHeadlessContext(false);
    made->release();
    return made;
  }();
  return *context;
}
class GlTurn {
 public:
  GlTurn() : lock_(glMutex()) { glContext().makeCurrent(); }
  ~GlTurn() { glContext().release(); }
  GlTurn(const GlTurn&) = delete;
  GlTurn& operator=(const GlTurn&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
};

// {"camera.f_number": 1.4} as --set assignments, each value as JSON.
std::vector<std::string> assignments(const py::dict& set) {
  const py::object dumps = py::module_::import("json").attr("dumps");
  std::vector<std::string> out;
  for (const auto& [key, value] : set)
    out.push_back(py::str(key).cast<std::string>() + "=" + dumps(value).cast<std::string>());
  return out;
}

bool isCameraField(const std::string& assignment) {
  return assignment.rfind("camera.", 0) == 0;
}

py::array_t<float> toArray(const ImageF& image) {
  py::array_t<float> array({image.height, image.width, 4});
  std::copy(image.rgba.begin(), image.rgba.end(), array.mutable_data());
  return array;
}

// A scalar image (the value in R, G and B) as H × W × 1.
py::array_t<float> toScalarArray(const ImageF& image) {
  py::array_t<float> array({image.height, image.width, 1});
  float* dst = array.mutable_data();
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i) dst[i] = image.rgba[i * 4];
  return array;
}

// H × W × 1 as a scalar image: the value in R, G and B, alpha one.
ImageF fromScalarArray(const py::array_t<float, py::array::c_style | py::array::forcecast>& a) {
  const int h = int(a.shape(0)), w = int(a.shape(1));
  ImageF image{w, h, std::vector<float>(size_t(w) * h * 4, 1.0f)};
  for (size_t i = 0; i < size_t(w) * h; ++i)
    image.rgba[i * 4] = image.rgba[i * 4 + 1] = image.rgba[i * 4 + 2] = a.data()[i];
  return image;
}

// An H × W × 3 or 4 float array (row 0 at the top), alpha one where it has none.
ImageF toImage(const py::array_t<float, py::array::c_style | py::array::forcecast>& array) {
  if (array.ndim() != 3 || (array.shape(2) != 3 && array.shape(2) != 4))
    throw InputError("expected an H x W x 3 or H x W x 4 array, got " +
                     std::to_string(array.ndim()) + " dimensions");
  const int h = int(array.shape(0)), w = int(array.shape(1)), c = int(array.shape(2));
  ImageF image{w, h, std::vector<float>(size_t(w) * h * 4, 1.0f)};
  const float* src = array.data();
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int k = 0; k < c; ++k) image.rgba[i * 4 + k] = src[i * c + k];
  return image;
}

class PyRenderer {
 public:
  PyRenderer(std::string graph, std::optional<std::string> scene, std::pair<int, int> size,
             std::optional<int> cameraIndex, const py::dict& set)
      : graph_(std::move(graph)),
        scene_(std::move(scene)),
        size_(size.first, size.second),
        cameraIndex_(cameraIndex.value_or(0)),
        base_(assignments(set)) {
    if (size_.x < 1 || size_.y < 1)
      throw InputError("size (" + std::to_string(size_.x) + ", " + std::to_string(size_.y) +
                       "): a size of zero");
    compile({});
  }
  // Its GL objects go while the context is current.
  ~PyRenderer() {
    const py::gil_scoped_release free;
    const GlTurn turn;
    aovs_.reset();
    renderer_.reset();
  }
  PyRenderer(const PyRenderer&) = delete;
  PyRenderer& operator=(const PyRenderer&) = delete;

  // The graph's outputs by slot name (PASS.SLOT where two share one), each H × W × 4 linear;
  // and the AOVs asked for by name (allfocus H × W × 4, the others H × W × 1).
  py::dict render(const py::dict& set, const std::vector<std::string>& aov) {
    std::vector<std::string> camera, others;
    for (const auto& a : assignments(set)) (isCameraField(a) ? camera : others).push_back(a);
    const std::vector<std::string> names =
        aov.empty() ? std::vector<std::string>{} : parseAovList(join(aov, ","), "aov");
    if (others != passSet_) compile(others);
    std::vector<ImageF> images;
    std::map<std::string, ImageF> buffers;
    {
      const py::gil_scoped_release free;
      const GlTurn turn;
      renderer_->setCameraOverrides(camera);
      if (!names.empty()) {
        if (!aovs_)
          aovs_ = std::make_unique<AovRenderer>(*renderer_, request(passSet_), glContext());
        buffers = aovs_->render(names, camera);
      }
      renderer_->render(true);
      for (size_t i = 0; i < renderer_->graph().file.outputs.size(); ++i)
        images.push_back(renderer_->output(i));
    }
    const auto& outputs = renderer_->graph().file.outputs;
    py::dict result;
    for (size_t i = 0; i < outputs.size(); ++i) {
      int sharing = 0;
      for (const auto& o : outputs) sharing += o.slot == outputs[i].slot ? 1 : 0;
      result[py::str(sharing > 1 ? outputs[i].text() : outputs[i].slot)] = toArray(images[i]);
    }
    for (const auto& [name, image] : buffers)
      result[py::str(name)] = name == "allfocus" ? toArray(image) : toScalarArray(image);
    return result;
  }

  // lensJson's fields, infinity (JSON's null) as inf.
  py::dict lens() const {
    const nlohmann::json j =
        lensJson(summarizeLens(renderer_->camera(), size_), renderer_->camera());
    py::dict d = py::module_::import("json").attr("loads")(j.dump());
    for (auto item : d)
      if (item.second.is_none()) d[item.first] = INFINITY;
    return d;
  }

  // The live passes in the order they run.
  std::vector<std::string> passes() const {
    std::vector<std::string> names;
    for (int p : renderer_->graph().order)
      names.push_back(renderer_->graph().passes[size_t(p)].name);
    return names;
  }

  // The last render's milliseconds by pass, and by PASS/STAGE for the stages a pass names.
  std::vector<std::pair<std::string, double>> timings() const {
    std::vector<std::pair<std::string, double>> t;
    for (const auto& timing : renderer_->executor().timings())
      t.emplace_back(timing.name(), timing.milliseconds);
    return t;
  }

  int compiles() const { return compiles_; }

 private:
  // The graph compiled again with `passSet` (assignments to passes or the background) over the
  // constructor's; the scene stays loaded.
  RenderRequest request(const std::vector<std::string>& passSet) {
    std::vector<std::string> overrides = base_;
    overrides.insert(overrides.end(), passSet.begin(), passSet.end());
    return {.graphPath = graph_,
            .scene = scene_,
            .size = size_,
            .overrides = overrides,
            .cameraIndex = cameraIndex_,
            .sceneCache = &scenes_};
  }

  void compile(const std::vector<std::string>& passSet) {
    const RenderRequest made = request(passSet);
    const py::gil_scoped_release free;
    const GlTurn turn;
    // Made before the old one goes: a graph that fails leaves the renderer as it was.
    auto compiled = std::make_unique<Renderer>(made, glContext());
    renderer_ = std::move(compiled);
    aovs_.reset();  // the background may have changed with it
    passSet_ = passSet;
    ++compiles_;
  }

  std::string graph_;
  std::optional<std::string> scene_;
  glm::ivec2 size_;
  int cameraIndex_;
  std::vector<std::string> base_;
  std::vector<std::string> passSet_;
  SceneCache scenes_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<AovRenderer> aovs_;  // made on the first frame that asks for AOVs
  int compiles_ = 0;
};

py::dict compare(const py::array_t<float, py::array::c_style | py::array::forcecast>& a,
                 const py::array_t<float, py::array::c_style | py::array::forcecast>& b,
                 bool linear) {
  const ImageMetrics m = compareImages(toImage(a), toImage(b), linear);
  py::dict d;
  d["psnr"] = m.psnr;
  d["ssim"] = m.ssim;
  d["mae"] = m.mae;
  d["max"] = m.maxError;
  return d;
}

}  // namespace
}  // namespace dof::python

PYBIND11_MODULE(_dofgraph, m) {
  using dof::python::PyRenderer;
  m.doc() = "dofgraph: depth-of-field render graphs, from Python (docs/python.md)";
  py::register_exception<dof::InputError>(m, "InputError", PyExc_ValueError);
  py::class_<PyRenderer>(m, "Renderer")
      .def(py::init<std::string, std::optional<std::string>, std::pair<int, int>,
                    std::optional<int>, const py::dict&>(),
           py::arg("graph"), py::arg("scene") = py::none(),
           py::arg("size") = std::pair<int, int>(512, 512), py::arg("camera_index") = py::none(),
           py::arg("set") = py::dict(),
           "Compiles GRAPH (a graph file) on SCENE (a .gltf/.glb or builtin:NAME; the graph's "
           "own where None) at SIZE (width, height), with SET's assignments "
           "({'camera.f_number': 1.4, 'splat.spread': 'exact'})")
      .def("render", &PyRenderer::render, py::arg("set") = py::dict(),
           py::arg("aov") = std::vector<std::string>{},
           "Renders a frame: the graph's outputs by slot name, float32 H x W x 4, linear, row 0 "
           "at the top, and the AOVs AOV names (allfocus H x W x 4; depth in metres, inf for "
           "the sky, coc in signed pixels, disparity in 1/m: H x W x 1). SET's camera.* fields "
           "change the camera alone; any other field compiles the graph again (the scene stays "
           "loaded)")
      .def("lens", &PyRenderer::lens, "The lens and camera as rendered (dofgraph lens)")
      .def("passes", &PyRenderer::passes, "The live passes in the order they run")
      .def("timings", &PyRenderer::timings, "The last render's milliseconds by pass and stage")
      .def_property_readonly("compiles", &PyRenderer::compiles,
                             "How many times the graph was compiled");
  m.def(
      "render",
      [](std::string graph, std::optional<std::string> scene, std::pair<int, int> size,
         std::optional<int> cameraIndex, const py::dict& set, const std::vector<std::string>& aov) {
        return PyRenderer(std::move(graph), std::move(scene), size, cameraIndex, set)
            .render(py::dict(), aov);
      },
      py::arg("graph"), py::arg("scene") = py::none(),
      py::arg("size") = std::pair<int, int>(512, 512), py::arg("camera_index") = py::none(),
      py::arg("set") = py::dict(), py::arg("aov") = std::vector<std::string>{},
      "One frame of GRAPH: Renderer(...).render(aov=AOV)");
  m.def(
      "read_image",
      [](const std::string& path) { return dof::python::toArray(dof::readImage(path)); },
      py::arg("path"), "A .png, .exr, .pfm or .hdr as float32 H x W x 4, linear, row 0 at the top");
  m.def(
      "write_image",
      [](const std::string& path,
         const py::array_t<float, py::array::c_style | py::array::forcecast>& array) {
        const dof::ImageF image = array.ndim() == 3 && array.shape(2) == 1
                                      ? dof::python::fromScalarArray(array)
                                      : dof::python::toImage(array);
        dof::writeImage(path, image);
      },
      py::arg("path"), py::arg("image"),
      "Writes an H x W x 1, 3 or 4 float array as render --out writes (.png sRGB 8-bit, .exr "
      "or .pfm linear float), renamed into place whole");
  m.def("compare", &dof::python::compare, py::arg("a"), py::arg("b"), py::arg("linear") = false,
        "PSNR, SSIM, mean and max error of B against A, as dofgraph compare measures them");
}
