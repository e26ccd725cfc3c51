# Run by Blender (`blender -b --factory-startup --python-exit-code 1 --python THIS -- FILE.bvh`):
# imports a BVH export with Blender's own importer and checks what it built: an armature of the
# 16 segments, one keyframe per BVH frame, and the right forearm where the file's rotations put it
# (it must move during the elbow exercise). Exits non-zero (an exception) on any failure.
import sys

import bpy

path = sys.argv[sys.argv.index("--") + 1]
with open(path) as f:
    lines = f.read().splitlines()
frames = int(next(l for l in lines if l.startswith("Frames:")).split()[1])

bpy.ops.wm.read_factory_settings(use_empty=True)

# Debian's Blender 3.4 runs on Python 3.11, whose open() no longer accepts the mode 'rU' that the
# bundled BVH importer (io_anim_bvh/import_bvh.py) still passes. Give that module an open() that
# drops the 'U' (universal newlines are the default anyway); the importer itself is unchanged.
import builtins

import io_anim_bvh.import_bvh as _import_bvh

_builtin_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    return _builtin_open(file, mode.replace("U", ""), *args, **kwargs)


_import_bvh.open = _open_without_u
result = bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
assert result == {"FINISHED"}, result
armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
assert len(armatures) == 1, armatures
armature = armatures[0]
names = {b.name for b in armature.data.bones}
expected = {"pelvis", "thorax", "neck", "head", "upper_arm_l", "upper_arm_r", "forearm_l",
            "forearm_r", "hand_l", "hand_r", "thigh_l", "thigh_r", "shank_l", "shank_r",
            "foot_l", "foot_r"}
root = "SIMULATED_pelvis" if "SIMULATED_pelvis" in names else "pelvis"
assert names == (expected - {"pelvis"}) | {root}, sorted(names)
scene = bpy.context.scene
# One keyframe per BVH frame on every animated channel (the scene's range the importer sets is one
# frame longer than the file: it ends at start + count).
action = armature.animation_data.action
keys = {len(curve.keyframe_points) for curve in action.fcurves}
assert keys == {frames}, (keys, frames)

# The right hand's position over the exercise: it must travel (the elbow flexes 0-120 deg).
hand = armature.pose.bones["hand_r"]
positions = []
for frame in range(scene.frame_start, scene.frame_start + frames, max(1, frames // 50)):
    scene.frame_set(frame)
    positions.append((armature.matrix_world @ hand.head).copy())
travel = max((p - positions[0]).length for p in positions)
print("BVH import: %d bones, %d frames, right wrist travels up to %.3f (Blender units)"
      % (len(names), frames, travel))
assert travel > 0.05 * armature.dimensions.length, travel
