# Times Blender's bisect + fill on the cut benchmark's inputs (run by
# scripts/bench-cut-peers.sh through `blender --background --python`).
#
# For each INPUT.obj with INPUT.plane.json in the folder given after "--":
# import once, then per repetition cut a copy twice, keeping each side
# (bmesh.ops.bisect_plane with clear_inner / clear_outer), and fill the cut
# edges as Blender's Bisect operator does with "Fill" (triangle_fill with
# beauty and dissolve). Only bisect + fill are timed, not the copies.
# Prints one JSON line per input: {"name", "triangles", "ms" (median), "ok"}.
import bmesh
import bpy
import json
import os
import statistics
import sys
import time

folder = sys.argv[sys.argv.index("--") + 1]
repetitions = int(os.environ.get("BLENDER_REPETITIONS", "5"))

for entry in sorted(os.listdir(folder)):
    if not entry.endswith(".obj"):
        continue
    name = entry[:-4]
    with open(os.path.join(folder, name + ".plane.json")) as f:
        plane = json.load(f)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.wm.obj_import(filepath=os.path.join(folder, entry), forward_axis="NEGATIVE_Z", up_axis="Y")
    obj = bpy.context.selected_objects[0]
    source = bmesh.new()
    source.from_mesh(obj.data)
    # OBJ import may rotate into Blender's z-up frame: express the plane in the object's data frame.
    inverse = obj.matrix_world.inverted()
    co = inverse @ __import__("mathutils").Vector(plane["point"])
    no = (inverse.to_3x3() @ __import__("mathutils").Vector(plane["normal"])).normalized()
    times = []
    ok = True
    for _ in range(repetitions):
        elapsed = 0.0
        for keep_front in (True, False):
            bm = source.copy()
            geom = bm.verts[:] + bm.edges[:] + bm.faces[:]
            start = time.perf_counter()
            try:
                result = bmesh.ops.bisect_plane(bm, geom=geom, dist=1e-7, plane_co=co, plane_no=no,
                                                clear_inner=keep_front, clear_outer=not keep_front)
                edges = [e for e in result["geom_cut"] if isinstance(e, bmesh.types.BMEdge)]
                bmesh.ops.triangle_fill(bm, use_beauty=True, use_dissolve=True, edges=edges)
            except Exception:
                ok = False
            elapsed += time.perf_counter() - start
            bm.free()
        times.append(elapsed * 1000.0)
    print(json.dumps({"name": name, "triangles": len(source.faces), "ms": statistics.median(times), "ok": ok}),
          flush=True)
    source.free()
