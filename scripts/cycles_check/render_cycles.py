"""Renders one scene of scenes.py with Blender Cycles, as dofgraph's camera sees it.

Run by check-against-cycles.sh:
  blender -b --factory-startup --python render_cycles.py -- SCENE.json OUT.exr SIZE SAMPLES SEED

The boxes are built directly (no importer) as emission shaders of their colour, on black; the
camera is a thin lens with dofgraph's convention: horizontal sensor fit on a 36 mm sensor,
planar focus, aperture f/N, Blender's blades and rotation (which dofgraph follows). A box pixel
filter 1 px wide, no bounces, no denoising, no adaptive sampling: each pixel is the mean
radiance over its square and the aperture.
"""
import json
import math
import sys

import bpy
from mathutils import Matrix, Vector

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from scenes import BOX_FACES, box_corners  # noqa: E402


def blender_axes(p):
    """dofgraph's and glTF's y-up coordinates to Blender's z-up ones."""
    return Vector((p[0], -p[2], p[1]))


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    scene_path, out, size, samples, seed = args[0], args[1], int(args[2]), int(args[3]), int(args[4])
    scene = json.load(open(scene_path))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    s = bpy.context.scene

    for i, b in enumerate(scene["boxes"]):
        corners = [blender_axes(c) for c in box_corners(b)]
        mesh = bpy.data.meshes.new(f"box{i}")
        mesh.from_pydata(corners, [], [list(f) for f in BOX_FACES])
        material = bpy.data.materials.new(f"box{i}")
        material.use_nodes = True
        nodes = material.node_tree.nodes
        nodes.clear()
        emission = nodes.new("ShaderNodeEmission")
        emission.inputs["Color"].default_value = (*b["color"], 1.0)
        emission.inputs["Strength"].default_value = 1.0
        output = nodes.new("ShaderNodeOutputMaterial")
        material.node_tree.links.new(emission.outputs["Emission"], output.inputs["Surface"])
        mesh.materials.append(material)
        s.collection.objects.link(bpy.data.objects.new(f"box{i}", mesh))

    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    s.world = world

    c = scene["camera"]
    cam = bpy.data.cameras.new("camera")
    cam.lens = c["focal_length_mm"]
    cam.sensor_width = c["sensor_width_mm"]
    cam.sensor_fit = "HORIZONTAL"
    cam.clip_start, cam.clip_end = c["near"], c["far"]
    cam.dof.use_dof = True
    cam.dof.focus_distance = c["focus_distance_m"]
    cam.dof.aperture_fstop = c["f_number"]
    cam.dof.aperture_blades = c["aperture_blades"]
    cam.dof.aperture_rotation = math.radians(c["aperture_rotation_deg"])
    obj = bpy.data.objects.new("camera", cam)
    position, target, up = (blender_axes(c[k]) for k in ("position", "target", "up"))
    forward = (target - position).normalized()
    right = forward.cross(up).normalized()
    true_up = right.cross(forward)
    # A Blender camera looks down its local -z with +y up.
    obj.matrix_world = Matrix.Translation(position) @ Matrix(
        [[right.x, true_up.x, -forward.x, 0], [right.y, true_up.y, -forward.y, 0],
         [right.z, true_up.z, -forward.z, 0], [0, 0, 0, 1]])
    s.collection.objects.link(obj)
    s.camera = obj

    s.render.engine = "CYCLES"
    s.cycles.device = "CPU"
    s.cycles.samples = samples
    s.cycles.use_adaptive_sampling = False
    s.cycles.use_denoising = False
    s.cycles.seed = seed
    s.cycles.pixel_filter_type = "BOX"
    s.cycles.filter_width = 1.0
    s.cycles.max_bounces = 0
    s.render.resolution_x = s.render.resolution_y = size
    s.render.resolution_percentage = 100
    s.render.film_transparent = False
    s.view_settings.view_transform = "Standard"
    s.render.image_settings.file_format = "OPEN_EXR"
    s.render.image_settings.color_depth = "32"
    s.render.image_settings.color_mode = "RGBA"
    s.render.filepath = out
    bpy.ops.render.render(write_still=True)


main()
