#!/usr/bin/env python3
"""The external check's scenes, written once for both renderers.

Each scene is unlit boxes (colour = radiance) and a camera in dofgraph's convention (metres,
y up, the camera looking down -z by default). `write DIR` writes DIR/NAME.gltf (boxes with
KHR_materials_unlit, for dofgraph) and DIR/NAME.json (the boxes and the camera, for
render_cycles.py, and the --set arguments dofgraph renders the same camera with).
"""
import base64
import json
import math
import struct
import sys


def box(center, size, color, yaw_deg=0.0, pitch_deg=0.0):
    return {"center": list(center), "size": list(size), "color": list(color),
            "yaw_deg": yaw_deg, "pitch_deg": pitch_deg}


def rotated_cubes():
    boxes = []
    for i in range(12):
        z = -1.5 - 0.22 * i
        x = (((i * 5) % 12) / 11.0 - 0.5) * 0.5 * -z
        y = (((i * 7 + 3) % 11) / 10.0 - 0.5) * 0.5 * -z
        hue = i / 12.0
        color = [0.5 + 0.5 * math.cos(2 * math.pi * (hue + k / 3.0)) for k in range(3)]
        boxes.append(box([x, y, z], [0.06 + 0.01 * (i % 3)] * 3, color, 17.0 * i, 11.0 * i))
    return {"boxes": boxes,
            "camera": {"focal_length_mm": 50, "f_number": 0.7, "focus_distance_m": 2.5}}


def fence():
    # A grey wall at 4 m with dark grid lines one pixel wide at 128² (2.25 cm), in focus; 1 cm
    # bars at 0.6 m before it.
    boxes = [box([0, 0, -4.0], [3.0, 3.0, 0.02], [0.6, 0.6, 0.6])]
    for k in range(-7, 8):
        boxes.append(box([0.225 * k + 0.05, 0, -3.985], [0.0225, 3.0, 0.01], [0.05, 0.05, 0.05]))
        boxes.append(box([0, 0.225 * k + 0.05, -3.984], [3.0, 0.0225, 0.01], [0.05, 0.05, 0.05]))
    for k in range(-4, 5):
        boxes.append(box([0.06 * k + 0.013, 0, -0.6], [0.01, 0.5, 0.01], [0.8, 0.35, 0.1]))
    return {"boxes": boxes,
            "camera": {"focal_length_mm": 50, "f_number": 1.8, "focus_distance_m": 4.0}}


def pentagon_bokeh():
    # Small bright squares behind the focus (upright bokeh) and in front (point-reflected): a
    # pentagon is not symmetric under point reflection, so both orientations are checked.
    boxes = []
    for i, (x, y, z) in enumerate([(-0.5, 0.4, -6), (0.6, -0.3, -8), (0.0, 0.0, -10),
                                   (-0.09, -0.07, -1.0), (0.1, 0.06, -1.1)]):
        boxes.append(box([x, y, z], [0.012 * -z / 6 + 0.004] * 3, [4.0, 3.0 - i * 0.4, 1.0 + i * 0.5]))
    return {"boxes": boxes,
            "camera": {"focal_length_mm": 85, "f_number": 1.4, "focus_distance_m": 2.0,
                       "aperture_blades": 5, "aperture_rotation_deg": 10}}


def foreground():
    # Boxes 1 to 2 m away over a striped backdrop at 20 m, focused at 25 m: all in front.
    boxes = [box([0, 0, -20.0], [30, 30, 0.1], [0.5, 0.55, 0.6])]
    for k in range(-12, 13):
        boxes.append(box([1.1 * k, 0, -19.9], [0.3, 30, 0.05], [0.1, 0.1, 0.12]))
    for i in range(5):
        z = -1.0 - 0.25 * i
        boxes.append(box([(i - 2) * 0.12, 0.05 * (i % 2) - 0.02, z], [0.08, 0.1, 0.08],
                         [0.9, 0.3 + 0.15 * i, 0.1 + 0.2 * i], 25.0 * i))
    return {"boxes": boxes,
            "camera": {"focal_length_mm": 50, "f_number": 1.4, "focus_distance_m": 25.0}}


SCENES = {"rotated_cubes": rotated_cubes, "fence": fence, "pentagon_bokeh": pentagon_bokeh,
          "foreground": foreground}

CAMERA_DEFAULTS = {"position": [0, 0, 0], "target": [0, 0, -1], "up": [0, 1, 0],
                   "sensor_width_mm": 36, "aperture_blades": 0, "aperture_rotation_deg": 0,
                   "near": 0.05, "far": 200}


def box_corners(b):
    """The 8 corners of a box in world space, rotated by pitch (about x) then yaw (about y)."""
    cx, cy, cz = b["center"]
    hx, hy, hz = (s / 2 for s in b["size"])
    yaw, pitch = math.radians(b["yaw_deg"]), math.radians(b["pitch_deg"])
    out = []
    for sx, sy, sz in [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1),
                       (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]:
        x, y, z = sx * hx, sy * hy, sz * hz
        y, z = y * math.cos(pitch) - z * math.sin(pitch), y * math.sin(pitch) + z * math.cos(pitch)
        x, z = x * math.cos(yaw) + z * math.sin(yaw), -x * math.sin(yaw) + z * math.cos(yaw)
        out.append((cx + x, cy + y, cz + z))
    return out


# Counter-clockwise from outside, for the corner order of box_corners.
BOX_FACES = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]


def gltf(scene):
    """A glTF 2.0 file with one unlit material and mesh a box (flat-shaded, 24 vertices)."""
    data = bytearray()
    views, accessors, meshes, materials, nodes = [], [], [], [], []
    for i, b in enumerate(scene["boxes"]):
        corners = box_corners(b)
        positions, indices = [], []
        for face in BOX_FACES:
            base = len(positions)
            positions += [corners[k] for k in face]
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
        start = len(data)
        for p in positions:
            data += struct.pack("<3f", *p)
        views.append({"buffer": 0, "byteOffset": start, "byteLength": len(data) - start})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5126, "count": len(positions),
                          "type": "VEC3",
                          "min": [min(p[k] for p in positions) for k in range(3)],
                          "max": [max(p[k] for p in positions) for k in range(3)]})
        start = len(data)
        for k in indices:
            data += struct.pack("<I", k)
        views.append({"buffer": 0, "byteOffset": start, "byteLength": len(data) - start})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5125, "count": len(indices),
                          "type": "SCALAR"})
        materials.append({"name": f"box{i}", "pbrMetallicRoughness": {
            "baseColorFactor": b["color"] + [1.0], "metallicFactor": 0.0},
            "extensions": {"KHR_materials_unlit": {}}})
        meshes.append({"primitives": [{"attributes": {"POSITION": len(accessors) - 2},
                                       "indices": len(accessors) - 1, "material": i}]})
        nodes.append({"mesh": i})
    return {"asset": {"version": "2.0", "generator": "dofgraph scripts/cycles_check/scenes.py"},
            "extensionsUsed": ["KHR_materials_unlit"],
            "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," +
                         base64.b64encode(bytes(data)).decode()}],
            "bufferViews": views, "accessors": accessors, "materials": materials,
            "meshes": meshes, "nodes": nodes, "scenes": [{"nodes": list(range(len(nodes)))}],
            "scene": 0}


def dofgraph_settings(camera):
    return [f"camera.{key}={json.dumps(value, separators=(',', ':'))}" for key, value in camera.items()]


def main():
    if len(sys.argv) != 3 or sys.argv[1] != "write":
        sys.exit("usage: scenes.py write DIR")
    out = sys.argv[2]
    for name, make in SCENES.items():
        scene = make()
        scene["camera"] = {**CAMERA_DEFAULTS, **scene["camera"]}
        scene["dofgraph_set"] = dofgraph_settings(scene["camera"])
        with open(f"{out}/{name}.gltf", "w") as f:
            json.dump(gltf(scene), f)
        with open(f"{out}/{name}.json", "w") as f:
            json.dump(scene, f, indent=1)
    print(" ".join(SCENES))


if __name__ == "__main__":
    main()
