// psf: the point-spread function texture and its summed-area table, built on the CPU when the
// shape changes (the camera's aperture, or the pass' own parameters).
#include <optional>

#include "graph/registry.h"
#include "psf/psf.h"

namespace dof {
namespace {

class PsfPass : public Pass {
 public:
  explicit PsfPass(const ParamValues& p)
      : shape_(p.getString("shape")),
        blades_(p.getInt("blades")),
        rotation_(p.getFloat("rotation_deg")),
        scale_(p.getFloat("scale_r"), p.getFloat("scale_g"), p.getFloat("scale_b")),
        spherical_(p.getFloat("spherical")),
        file_(p.getString("file")),
        resolution_(p.getInt("resolution")) {
    if (shape_ == "file" && file_.empty())
      throw InputError("field 'file': shape \"file\" needs a PNG path in `file`");
  }

  std::vector<SlotDecl> slots() const override {
    return {SlotDecl::textureOut("psf", Format::RGBA32F, "the PSF, each channel integrating to one",
                                 TextureSize::absolute(resolution_, resolution_)),
            SlotDecl::textureOut("psf_sat", Format::RGBA32F, "its summed-area table, (n+1)²",
                                 TextureSize::absolute(resolution_ + 1, resolution_ + 1))};
  }

  void execute(PassContext& ctx) override {
    const PsfSpec spec = specFor(ctx.camera());
    if (built_ && spec == *built_) return;
    const Psf psf = makePsf(spec);
    const std::vector<glm::vec4> sat = summedAreaTable(psf);
    glTextureSubImage2D(ctx.resource("psf").id(), 0, 0, 0, psf.n, psf.n, GL_RGBA, GL_FLOAT,
                        psf.texels.data());
    glTextureSubImage2D(ctx.resource("psf_sat").id(), 0, 0, 0, psf.n + 1, psf.n + 1, GL_RGBA,
                        GL_FLOAT, sat.data());
    // Bilinear: the splat reads the table between its texels.
    glTextureParameteri(ctx.resource("psf_sat").id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(ctx.resource("psf_sat").id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    ctx.report("kn", psf.kn.g);
    built_ = spec;
  }

 private:
  PsfSpec specFor(const Camera& camera) const {
    PsfSpec s;
    s.resolution = resolution_;
    s.channelScale = scale_;
    s.spherical = spherical_;
    if (shape_ == "camera") {
      s.blades = camera.apertureBlades;
      s.rotationDeg = camera.apertureRotationDeg;
    } else if (shape_ == "polygon") {
      s.blades = blades_;
      s.rotationDeg = rotation_;
    } else if (shape_ == "file") {
      s.file = file_;
    }
    return s;
  }

  std::string shape_;
  int blades_;
  double rotation_;
  glm::dvec3 scale_;
  double spherical_;
  std::string file_;
  int resolution_;
  std::optional<PsfSpec> built_;
};

PassType makePsfPassType() {
  auto scale = [](const char* name, const char* channel) {
    return ParamDecl{.name = name,
                     .type = ParamType::Float,
                     .defaultValue = 1.0,
                     .min = 0.05,
                     .max = 1.0,
                     .doc = std::string("radius of the ") + channel +
                            " channel's aperture (chromatic aberration)"};
  };
  return {
      .name = "psf",
      .doc = "point-spread function: disk, N-gon, chromatic and spherical aberration, or a PNG",
      .params = {{.name = "shape",
                  .type = ParamType::Enum,
                  .defaultValue = "camera",
                  .choices = {"camera", "disk", "polygon", "file"},
                  .doc = "camera: the camera's aperture_blades and aperture_rotation_deg"},
                 {.name = "blades",
                  .type = ParamType::Int,
                  .defaultValue = 6,
                  .min = 3.0,
                  .max = 64.0,
                  .doc = "blades of the polygon shape"},
                 {.name = "rotation_deg",
                  .type = ParamType::Float,
                  .defaultValue = 0.0,
                  .min = -360.0,
                  .max = 360.0,
                  .doc = "rotation of the polygon shape"},
                 scale("scale_r", "red"),
                 scale("scale_g", "green"),
                 scale("scale_b", "blue"),
                 {.name = "spherical",
                  .type = ParamType::Float,
                  .defaultValue = 0.0,
                  .min = -1.0,
                  .max = 1.0,
                  .doc =
                      "spherical aberration: > 0 brighter toward the rim, < 0 toward the centre"},
                 {.name = "file",
                  .type = ParamType::String,
                  .defaultValue = "",
                  .doc = "PNG of the PSF (shape \"file\")"},
                 {.name = "resolution",
                  .type = ParamType::Int,
                  .defaultValue = 256,
                  .min = 16.0,
                  .max = 2048.0,
                  .doc = "texels a side"}},
      .create = [](const ParamValues& p) { return std::make_unique<PsfPass>(p); }};
}

}  // namespace
DOFGRAPH_REGISTER_PASS(makePsfPassType);
}  // namespace dof
