# SPDX-License-Identifier: GPL-3.0-or-later
# Blender's limited dissolve + triangulate on an OBJ, the operators timed in-process.
#   blender -b --factory-startup --python tools/bench/blender_dissolve.py -- IN.obj OUT.obj ANGLE_DEG
# Prints "RESULT <triangles> <seconds>".
import math
import sys
import time

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
src, dst, angle = args[0], args[1], float(args[2])
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=src)
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj
bpy.ops.object.mode_set(mode="EDIT")
bpy.ops.mesh.select_all(action="SELECT")
t0 = time.perf_counter()
bpy.ops.mesh.dissolve_limited(angle_limit=math.radians(angle))
bpy.ops.mesh.quads_convert_to_tris(quad_method="BEAUTY", ngon_method="BEAUTY")
seconds = time.perf_counter() - t0
bpy.ops.object.mode_set(mode="OBJECT")
triangles = sum(len(p.vertices) - 2 for p in obj.data.polygons)
bpy.ops.wm.obj_export(filepath=dst, export_selected_objects=True, export_materials=False,
                      export_uv=False, export_normals=False)
print("RESULT %d %.6f" % (triangles, seconds))
