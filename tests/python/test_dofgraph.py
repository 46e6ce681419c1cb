"""The Python module against the command line it shares its code with: the same pixels, the
same messages; the camera changed without compiling again; the GIL free while a frame renders."""
import os
import subprocess
import threading

import numpy as np
import pytest

import dofgraph

SOURCE = os.environ["DOFGRAPH_SOURCE_DIR"]
BINARY = os.environ["DOFGRAPH_BINARY_DIR"]
DEFAULT = os.path.join(SOURCE, "graphs", "ppll_dof.json")
PINHOLE = os.path.join(SOURCE, "graphs", "pinhole.json")


def read_pfm(path):
    """A colour PFM as H x W x 3 float32, row 0 at the top (the file's rows run bottom-up)."""
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF"
        width, height = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.fromfile(f, dtype="<f4" if scale < 0 else ">f4")
    return data.reshape(height, width, 3)[::-1]


def cli_render(tmp_path, graph, *args):
    out = str(tmp_path / "cli.pfm")
    run = subprocess.run([os.path.join(BINARY, "dofgraph"), "render", graph, "--out", out, *args],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return read_pfm(out)


# The default graph's splats are added in the order a compute pass appends them, which varies
# from run to run: its far and in-focus sums are half floats, whose last bit is 2^-11 of the
# value (6.2e-4 seen between two renders of one frame under load). The pinhole graph's pixels
# are the same bit for bit.
SAME_RUN_TO_RUN = {PINHOLE: 0.0, DEFAULT: 2e-3}


@pytest.mark.parametrize("graph", [PINHOLE, DEFAULT])
def test_outputs_are_the_command_lines_pixels(tmp_path, graph):
    cli = cli_render(tmp_path, graph, "--scene", "builtin:cubes", "--size", "64x48",
                     "--set", "camera.f_number=2")
    out = dofgraph.render(graph, scene="builtin:cubes", size=(64, 48),
                          set={"camera.f_number": 2})
    color = out["color"]
    assert color.dtype == np.float32 and color.shape == (48, 64, 4)
    # Row 0 at the top, as the file's.
    assert np.abs(color[..., :3] - cli).max() <= SAME_RUN_TO_RUN[graph]


def test_a_camera_change_does_not_compile_again_and_equals_a_fresh_render():
    # The margin rendered past the frame is the compiled graph's (its resources' size): named,
    # it is the fresh render's too.
    base = {"camera.overscan_px": 6}
    r = dofgraph.Renderer(DEFAULT, scene="builtin:plant", size=(64, 64), set=base)
    first = r.render()["color"]
    pulled = r.render(set={"camera.focus_distance_m": 1.5, "camera.f_number": 1.4})["color"]
    again = r.render()["color"]
    assert r.compiles == 1
    assert np.abs(first - pulled).max() > 0.01
    # A set applies to its own frame only.
    assert np.abs(first - again).max() <= SAME_RUN_TO_RUN[DEFAULT]
    fresh = dofgraph.render(DEFAULT, scene="builtin:plant", size=(64, 64),
                            set={**base, "camera.focus_distance_m": 1.5, "camera.f_number": 1.4})
    assert np.abs(pulled - fresh["color"]).max() <= SAME_RUN_TO_RUN[DEFAULT]
    # A pass' parameter is a new graph: compiled again, the scene kept.
    r.render(set={"splat.spread": "exact"})
    assert r.compiles == 2


def test_errors_raise_input_error_with_the_command_lines_message(tmp_path):
    run = subprocess.run([os.path.join(BINARY, "dofgraph"), "render", PINHOLE, "--out",
                          str(tmp_path / "x.png"), "--set", "forward.samples=99"],
                         capture_output=True, text=True)
    assert run.returncode == 2
    with pytest.raises(dofgraph.InputError) as error:
        dofgraph.Renderer(PINHOLE, set={"forward.samples": 99})
    assert str(error.value) in run.stderr
    assert "pass 'forward': field 'samples': value 99 is outside [1, 16]" in str(error.value)
    r = dofgraph.Renderer(PINHOLE, size=(16, 16))
    with pytest.raises(dofgraph.InputError, match="field 'camera.f_number': must be > 0"):
        r.render(set={"camera.f_number": 0})
    assert r.render()["color"].shape == (16, 16, 4)  # the renderer still works
    with pytest.raises(dofgraph.InputError, match="no such built-in scene"):
        dofgraph.render(PINHOLE, scene="builtin:nope")
    with pytest.raises(dofgraph.InputError, match="a size of zero"):
        dofgraph.render(PINHOLE, size=(0, 4))


def test_lens_is_what_dofgraph_lens_says():
    r = dofgraph.Renderer(PINHOLE, size=(64, 32),
                          set={"camera.focal_length_mm": 50, "camera.f_number": 2,
                               "camera.focus_distance_m": 3})
    lens = r.lens()
    assert lens["aperture_diameter_mm"] == pytest.approx(25.0)  # 50 mm / 2
    assert lens["focus_distance_m"] == pytest.approx(3.0)
    assert (lens["width_px"], lens["height_px"]) == (64, 32)
    assert lens["far_limit_m"] > lens["focus_distance_m"] > lens["near_limit_m"]
    assert r.passes() == ["forward"]
    r.render()
    assert [name for name, ms in r.timings()] == ["forward"]


def test_compare_measures_as_dofgraph_compare():
    a = np.zeros((8, 8, 3), np.float32)
    b = np.full((8, 8, 3), 0.1, np.float32)
    m = dofgraph.compare(a, b, linear=True)
    assert m["psnr"] == pytest.approx(20.0)  # MSE 0.01 against a peak of one
    assert m["mae"] == pytest.approx(0.1) and m["max"] == pytest.approx(0.1)
    assert dofgraph.compare(a, a)["psnr"] == float("inf")
    with pytest.raises(dofgraph.InputError):
        dofgraph.compare(a, np.zeros((4, 8, 3), np.float32))


def test_the_gil_is_free_while_a_frame_renders():
    r = dofgraph.Renderer(DEFAULT, scene="builtin:cubes", size=(256, 256))
    done = threading.Event()
    worker = threading.Thread(target=lambda: (r.render(), done.set()))
    worker.start()
    spins = 0
    while not done.is_set():
        spins += 1
    worker.join()
    assert spins > 10000, spins  # the interpreter ran on while the frame rendered


QUAD = os.path.join(SOURCE, "tests", "fuzz", "corpus", "gltf", "indexed_quad.gltf")
QUAD_CAMERA = {"camera.position": [0, 0, 0], "camera.target": [0, 0, -1],
               "camera.focus_distance_m": 2, "camera.f_number": 2}


def test_aovs_are_worked_by_hand_and_the_command_lines(tmp_path):
    # A 2 m square 3 m ahead, focus 2 m, f/2, 50 mm on 36 mm, 64 px wide: depth 3, CoC
    # A·f·|Z−Zf| / (Z·Zf) · 64 px / 36 mm, disparity 1/3; the sky inf and 0.
    out = dofgraph.render(PINHOLE, scene=QUAD, size=(64, 48), set=QUAD_CAMERA,
                          aov=["allfocus", "depth", "coc", "disparity"])
    assert out["depth"].shape == (48, 64, 1) and out["allfocus"].shape == (48, 64, 4)
    assert out["depth"][24, 32, 0] == 3.0
    assert np.isinf(out["depth"][0, 0, 0])
    assert out["coc"][24, 32, 0] == pytest.approx(0.025 * 0.05 * 1 / (3 * 2) * 64 / 0.036, abs=1e-5)
    assert out["disparity"][24, 32, 0] == pytest.approx(1 / 3)
    assert out["disparity"][0, 0, 0] == 0.0
    assert np.array_equal(out["allfocus"], out["color"])  # the pinhole graph is all in focus
    png = str(tmp_path / "q.png")
    args = ["--scene", QUAD, "--size", "64x48", "--aov", "allfocus,depth,coc,disparity"]
    for key, value in QUAD_CAMERA.items():
        args += ["--set", f"{key}={value}".replace(" ", "")]
    run = subprocess.run([os.path.join(BINARY, "dofgraph"), "render", PINHOLE, "--out", png, *args],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    for name in ("depth", "coc", "disparity"):
        cli = dofgraph.read_image(str(tmp_path / f"q.{name}.exr"))
        assert np.array_equal(cli[..., 0], out[name][..., 0]), name  # bit for bit
    assert np.array_equal(dofgraph.read_image(str(tmp_path / "q.allfocus.exr")), out["allfocus"])
    with pytest.raises(dofgraph.InputError, match="unknown AOV 'dpth'"):
        dofgraph.render(PINHOLE, size=(8, 8), aov=["dpth"])
