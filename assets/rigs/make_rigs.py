# Builds Skitter's third-party test rigs from scratch in Blender and exports them with Blender's own
# glTF exporter. The rigs use conventions unlike Skitter's generated spiders, so the automatic rig
# binding (issue 10) is tested on what real exports look like. See README.md beside this file.
#
#   blender -b --factory-startup --python assets/rigs/make_rigs.py -- OUTDIR
#
# Made with Debian's Blender 3.4.1. Everything below is plain arithmetic on fixed numbers, so the
# same Blender writes the same bytes every run.

import math
import os
import sys

import bmesh
import bpy
from mathutils import Matrix, Vector

FPS = 30
UP = Vector((0.0, 0.0, 1.0))


def P(x, f, z):
    # Creature frame -> Blender world: Blender's front view looks along +Y, so a creature faces -Y
    # and its left side (.L) is +X. The exporter turns this into glTF +Z forward, +Y up.
    return Vector((x, -f, z))


FORWARD = P(0, 1, 0)


class Rig:
    """Collects bones and skinned geometry in world space (metres); build() writes them out."""

    def __init__(self, name, armature_name, matrix_world):
        self.name = name
        self.armature_name = armature_name
        self.matrix_world = matrix_world
        self.bones = []  # dicts in creation order (parents first)
        self.verts = []
        self.faces = []
        self.face_material = []
        self.weights = []  # per vertex: list of (bone, weight)
        self.materials = []

    def bone(self, name, head, tail, parent=None, connect=False, deform=True):
        self.bones.append(dict(name=name, head=Vector(head), tail=Vector(tail), parent=parent,
                               connect=connect, deform=deform))
        return name

    def chain(self, names, points, parent=None, connect_first=False):
        prev = parent
        for i, name in enumerate(names):
            self.bone(name, points[i], points[i + 1], parent=prev,
                      connect=(i > 0) or connect_first)
            prev = name
        return names

    def material(self, name, rgb):
        self.materials.append((name, rgb))
        return len(self.materials) - 1

    def _add_vert(self, p, w):
        self.verts.append(Vector(p))
        self.weights.append(w)
        return len(self.verts) - 1

    def tube(self, head, tail, r0, r1, weights_head, weights_body, mat, sides=8, lift=0.0,
             flatten=1.0):
        """A capped tube from head to tail. The head ring carries weights_head (the blend with the
        parent bone), the middle and tail rings weights_body. lift raises the whole tube (foot pads
        resting on the ground), flatten squashes it vertically."""
        head = Vector(head) + UP * lift
        tail = Vector(tail) + UP * lift
        axis = (tail - head).normalized()
        ref = UP if abs(axis.dot(UP)) < 0.9 else FORWARD
        u = axis.cross(ref).normalized()
        v = axis.cross(u).normalized()
        rings = []
        for t, r, w in ((0.0, r0, weights_head), (0.5, 0.5 * (r0 + r1), weights_body),
                        (1.0, r1, weights_body)):
            c = head.lerp(tail, t)
            ring = []
            for k in range(sides):
                a = 2.0 * math.pi * k / sides
                off = u * (r * math.cos(a)) + v * (r * math.sin(a))
                off.z *= flatten
                ring.append(self._add_vert(c + off, w))
            rings.append(ring)
        for ra, rb in zip(rings, rings[1:]):
            for k in range(sides):
                k1 = (k + 1) % sides
                self._face((ra[k], ra[k1], rb[k1], rb[k]), mat)
        cap0 = self._add_vert(head - axis * (0.3 * r0), weights_head)
        cap1 = self._add_vert(tail + axis * (0.3 * r1), weights_body)
        for k in range(sides):
            k1 = (k + 1) % sides
            self._face((cap0, rings[0][k1], rings[0][k]), mat)
            self._face((cap1, rings[2][k], rings[2][k1]), mat)

    def ellipsoid(self, center, radii, weights, mat, rings=8, segments=16):
        center = Vector(center)
        top = self._add_vert(center + Vector((0, 0, radii[2])), weights)
        grid = []
        for i in range(1, rings):
            th = math.pi * i / rings
            row = []
            for k in range(segments):
                ph = 2.0 * math.pi * k / segments
                p = Vector((radii[0] * math.sin(th) * math.cos(ph),
                            radii[1] * math.sin(th) * math.sin(ph), radii[2] * math.cos(th)))
                row.append(self._add_vert(center + p, weights))
            grid.append(row)
        bottom = self._add_vert(center - Vector((0, 0, radii[2])), weights)
        for k in range(segments):
            k1 = (k + 1) % segments
            self._face((top, grid[0][k], grid[0][k1]), mat)
            self._face((bottom, grid[-1][k1], grid[-1][k]), mat)
        for ra, rb in zip(grid, grid[1:]):
            for k in range(segments):
                k1 = (k + 1) % segments
                self._face((ra[k], rb[k], rb[k1], ra[k1]), mat)

    def _face(self, idx, mat):
        self.faces.append(tuple(idx))
        self.face_material.append(mat)

    def skin_bone(self, name, r0, r1, mat, blend_with=None, **kw):
        """Tube around bone `name`; its head ring is shared half and half with blend_with."""
        b = next(b for b in self.bones if b["name"] == name)
        wh = [(name, 0.5), (blend_with, 0.5)] if blend_with else [(name, 1.0)]
        self.tube(b["head"], b["tail"], r0, r1, wh, [(name, 1.0)], mat, **kw)

    def build(self):
        scene = bpy.context.scene
        arm = bpy.data.armatures.new(self.armature_name)
        arm_obj = bpy.data.objects.new(self.armature_name, arm)
        scene.collection.objects.link(arm_obj)
        arm_obj.matrix_world = self.matrix_world
        inv = self.matrix_world.inverted()
        inv3 = inv.to_3x3()
        bpy.context.view_layer.objects.active = arm_obj
        arm_obj.select_set(True)
        bpy.ops.object.mode_set(mode="EDIT")
        for b in self.bones:
            eb = arm.edit_bones.new(b["name"])
            eb.head = inv @ b["head"]
            eb.tail = inv @ b["tail"]
            # Roll: the bone's Z axis towards the creature's up, or its forward for upright bones.
            axis = (b["tail"] - b["head"]).normalized()
            ref = UP if abs(axis.dot(UP)) < 0.9 else FORWARD
            eb.align_roll((inv3 @ ref).normalized())
            if b["parent"]:
                eb.parent = arm.edit_bones[b["parent"]]
                eb.use_connect = b["connect"]
            eb.use_deform = b["deform"]
        bpy.ops.object.mode_set(mode="OBJECT")

        # The skinned mesh is a child of the armature with an identity local transform, so its
        # vertices are in armature space (centimetres under the hexapod's 0.01 scale).
        me = bpy.data.meshes.new(self.name + "_mesh")
        me.from_pydata([inv @ v for v in self.verts], [], self.faces)
        for name, rgb in self.materials:
            mat = bpy.data.materials.new(name)
            mat.use_nodes = True
            bsdf = mat.node_tree.nodes["Principled BSDF"]
            bsdf.inputs["Base Color"].default_value = (*rgb, 1.0)
            bsdf.inputs["Roughness"].default_value = 0.6
            me.materials.append(mat)
        for poly, m in zip(me.polygons, self.face_material):
            poly.material_index = m
            poly.use_smooth = True
        bm = bmesh.new()
        bm.from_mesh(me)
        bmesh.ops.recalc_face_normals(bm, faces=bm.faces)
        bm.to_mesh(me)
        bm.free()
        me.update()
        mesh_obj = bpy.data.objects.new(self.name, me)
        scene.collection.objects.link(mesh_obj)
        mesh_obj.parent = arm_obj
        mod = mesh_obj.modifiers.new("Armature", "ARMATURE")
        mod.object = arm_obj
        groups = {}
        for b in self.bones:
            if b["deform"]:
                groups[b["name"]] = mesh_obj.vertex_groups.new(name=b["name"])
        for i, ws in enumerate(self.weights):
            for bone, w in ws:
                groups[bone].add([i], w, "REPLACE")
        return arm_obj, mesh_obj


def key_rotations(arm_obj, action_name, keys):
    """An idle clip: keys = {bone: [(frame, axis, degrees), ...]} as bone-local rotations."""
    arm_obj.animation_data_create()
    action = bpy.data.actions.new(action_name)
    arm_obj.animation_data.action = action
    for bone, frames in keys.items():
        pb = arm_obj.pose.bones[bone]
        pb.rotation_mode = "QUATERNION"
        for frame, axis, deg in frames:
            pb.rotation_quaternion = Matrix.Rotation(math.radians(deg), 4, axis).to_quaternion()
            pb.keyframe_insert("rotation_quaternion", frame=frame)
        pb.rotation_quaternion = (1, 0, 0, 0)


def key_locations(arm_obj, action_name, keys):
    arm_obj.animation_data_create()
    action = arm_obj.animation_data.action or bpy.data.actions.new(action_name)
    arm_obj.animation_data.action = action
    for bone, frames in keys.items():
        pb = arm_obj.pose.bones[bone]
        for frame, loc in frames:
            pb.location = loc
            pb.keyframe_insert("location", frame=frame)
        pb.location = (0, 0, 0)


# --- hexapod: centimetres, .L/.R names, leg chains as separate armature roots ---------------------
def hexapod():
    # A cm rig: the armature object carries a 0.01 scale and its bones are in centimetres.
    rig = Rig("Hexapod", "HexapodArmature", Matrix.Diagonal((0.01, 0.01, 0.01, 1.0)))
    shell = rig.material("hexapod_shell", (0.20, 0.35, 0.15))
    limb = rig.material("hexapod_limb", (0.10, 0.12, 0.08))
    rig.bone("Thorax", P(0, -0.06, 0.08), P(0, 0.06, 0.08))
    rig.bone("Head", P(0, 0.06, 0.085), P(0, 0.10, 0.09), parent="Thorax", connect=False)
    rig.ellipsoid(P(0, 0, 0.08), (0.035, 0.075, 0.022), [("Thorax", 1.0)], shell)
    rig.ellipsoid(P(0, 0.08, 0.085), (0.022, 0.022, 0.018), [("Head", 1.0)], shell)
    for s, side in ((1, "L"), (-1, "R")):
        # Mandibles: two-bone chains ending at leaves well above the ground (decoys).
        names = [f"Mandible.{side}", f"Mandible.{side}.001"]
        rig.chain(names, [P(s * 0.012, 0.095, 0.08), P(s * 0.028, 0.125, 0.072),
                          P(s * 0.012, 0.15, 0.066)], parent="Head")
        rig.skin_bone(names[0], 0.005, 0.004, limb, blend_with="Head")
        rig.skin_bone(names[1], 0.004, 0.002, limb, blend_with=names[0])
        for part, f, df in (("Front", 0.045, 0.035), ("Middle", 0.0, 0.0), ("Hind", -0.045, -0.04)):
            names = [f"Leg{part}.{side}", f"Leg{part}.{side}.001", f"Leg{part}.{side}.002"]
            hip = P(s * 0.028, f, 0.075)
            knee = P(s * 0.075, f + df, 0.115)
            foot = P(s * 0.12, f + 2 * df, 0.0)
            out = (foot - knee)
            out.z = 0.0
            toe = foot + out.normalized() * 0.018
            # No parent: each leg is its own root beside the Thorax, as in many exported rigs.
            rig.chain(names, [hip, knee, foot, toe], parent=None)
            rig.skin_bone(names[0], 0.010, 0.008, limb, blend_with="Thorax")
            rig.skin_bone(names[1], 0.008, 0.004, limb, blend_with=names[0])
            rig.skin_bone(names[2], 0.005, 0.004, limb, blend_with=names[1], lift=0.004,
                          flatten=0.8)
    arm_obj, _ = rig.build()
    key_rotations(arm_obj, "HexapodIdle", {
        "Head": [(1, "Z", 0), (16, "Z", 8), (31, "Z", 0)],
        "Mandible.L": [(1, "Z", 0), (16, "Z", 15), (31, "Z", 0)],
        "Mandible.R": [(1, "Z", 0), (16, "Z", -15), (31, "Z", 0)],
    })


# --- quadruped: 3-bone legs plus a toe, digitigrade hind legs, tail, antennae, Y-up armature ------
def quadruped():
    # An armature rotated +90 degrees about X with its bones authored Y-up (as FBX imports arrive).
    rig = Rig("Quadruped", "QuadrupedArmature", Matrix.Rotation(math.radians(90), 4, "X"))
    fur = rig.material("quadruped_fur", (0.55, 0.35, 0.18))
    dark = rig.material("quadruped_dark", (0.20, 0.12, 0.08))
    rig.bone("body", P(0, -0.32, 0.6), P(0, 0.32, 0.6))
    rig.ellipsoid(P(0, 0, 0.6), (0.17, 0.40, 0.15), [("body", 1.0)], fur)
    rig.chain(["neck", "head"], [P(0, 0.34, 0.64), P(0, 0.46, 0.74), P(0, 0.62, 0.74)],
              parent="body")
    rig.skin_bone("neck", 0.08, 0.07, fur, blend_with="body")
    rig.ellipsoid(P(0, 0.54, 0.75), (0.08, 0.11, 0.08), [("head", 1.0)], fur)
    tail = ["tail_1", "tail_2", "tail_3", "tail_4"]
    rig.chain(tail, [P(0, -0.36, 0.62), P(0, -0.50, 0.64), P(0, -0.64, 0.60), P(0, -0.76, 0.52),
                     P(0, -0.85, 0.42)], parent="body")
    prev = "body"
    for i, name in enumerate(tail):
        rig.skin_bone(name, 0.05 - 0.01 * i, 0.04 - 0.01 * i, fur, blend_with=prev)
        prev = name
    for s, side in ((1, "l"), (-1, "r")):
        ant = [f"antenna_{side}_1", f"antenna_{side}_2"]
        rig.chain(ant, [P(s * 0.03, 0.58, 0.80), P(s * 0.08, 0.64, 0.94), P(s * 0.12, 0.76, 1.02)],
                  parent="head")
        rig.skin_bone(ant[0], 0.012, 0.009, dark, blend_with="head")
        rig.skin_bone(ant[1], 0.009, 0.004, dark, blend_with=ant[0])
        x = s * 0.16
        # Front legs bend their middle joint backwards; the hind legs are digitigrade: the knee
        # points forwards and the raised hock backwards.
        legs = {
            "f": [P(s * 0.13, 0.28, 0.55), P(x, 0.22, 0.32), P(x, 0.27, 0.10), P(x, 0.29, 0.0),
                  P(x, 0.37, 0.0)],
            "h": [P(s * 0.13, -0.28, 0.55), P(x, -0.18, 0.36), P(x, -0.36, 0.14),
                  P(x, -0.33, 0.0), P(x, -0.25, 0.0)],
        }
        for end, pts in legs.items():
            names = [f"leg_{end}{side}_{i}" for i in range(1, 5)]
            rig.chain(names, pts, parent="body")
            rig.skin_bone(names[0], 0.07, 0.05, fur, blend_with="body")
            rig.skin_bone(names[1], 0.05, 0.04, fur, blend_with=names[0])
            rig.skin_bone(names[2], 0.04, 0.035, fur, blend_with=names[1])
            rig.skin_bone(names[3], 0.035, 0.03, dark, blend_with=names[2], lift=0.02,
                          flatten=0.6)
    arm_obj, _ = rig.build()
    key_rotations(arm_obj, "QuadrupedIdle", {
        "tail_1": [(1, "Z", 0), (16, "Z", 12), (31, "Z", 0)],
        "tail_2": [(1, "Z", 0), (16, "Z", 12), (31, "Z", 0)],
        "antenna_l_1": [(1, "X", 0), (16, "X", 10), (31, "X", 0)],
        "antenna_r_1": [(1, "X", 0), (16, "X", 10), (31, "X", 0)],
    })


# --- octopod: IK control and pole bones, a prop mesh, armature rotated about the vertical ---------
def octopod():
    rig = Rig("Octopod", "OctopodRig", Matrix.Rotation(math.radians(90), 4, "Z"))
    chitin = rig.material("octopod_chitin", (0.30, 0.22, 0.35))
    limb = rig.material("octopod_limb", (0.15, 0.10, 0.18))
    # A control root on the ground that nothing is weighted to; the body hangs under it.
    rig.bone("root", P(0, 0, 0), P(0, 0.10, 0), deform=False)
    rig.bone("body", P(0, -0.04, 0.12), P(0, 0.05, 0.12), parent="root")
    rig.bone("abdomen", P(0, -0.045, 0.13), P(0, -0.17, 0.15), parent="body")
    rig.ellipsoid(P(0, 0.005, 0.12), (0.045, 0.055, 0.03), [("body", 1.0)], chitin)
    rig.ellipsoid(P(0, -0.11, 0.14), (0.06, 0.075, 0.05), [("abdomen", 1.0)], chitin)
    iks = []
    for s, side in ((1, "L"), (-1, "R")):
        for i, (f, deg) in enumerate(((0.035, 40), (0.012, 75), (-0.012, 105), (-0.035, 140)), 1):
            a = math.radians(deg)
            d = Vector((s * math.sin(a), 0, 0)) + FORWARD * math.cos(a)  # outward, in the ground
            hip = P(s * 0.03, f, 0.11)
            knee = hip + d * 0.07 + UP * 0.07
            ankle = hip + d * 0.15 + UP * (0.05 - 0.11)
            foot = hip + d * 0.19 + UP * (0.0 - 0.11)
            tip = foot + d * 0.02
            names = [f"{side}{i}_femur", f"{side}{i}_tibia", f"{side}{i}_tarsus", f"{side}{i}_tip"]
            rig.chain(names, [hip, knee, ankle, foot, tip], parent="body")
            rig.skin_bone(names[0], 0.012, 0.009, limb, blend_with="body")
            rig.skin_bone(names[1], 0.009, 0.007, limb, blend_with=names[0])
            rig.skin_bone(names[2], 0.007, 0.004, limb, blend_with=names[1])
            rig.skin_bone(names[3], 0.004, 0.003, limb, blend_with=names[2], lift=0.003)
            # IK target at the foot and a pole above the knee: control bones, weighted to nothing.
            rig.bone(f"IK_{side}{i}", foot, foot + d * 0.04, parent="root", deform=False)
            rig.bone(f"Pole_{side}{i}", knee + UP * 0.12, knee + UP * 0.15, parent="root",
                     deform=False)
            iks.append((names[2], f"IK_{side}{i}", f"Pole_{side}{i}", names))
    arm_obj, _ = rig.build()
    for bone, target, pole, names in iks:
        add_ik(arm_obj, bone, target, pole, names)
    key_locations(arm_obj, "OctopodIdle", {
        # The body bobs in its own frame (bone Z is up); the IK keeps the feet planted.
        "body": [(1, (0, 0, 0)), (16, (0, 0, -0.012)), (31, (0, 0, 0))],
    })
    # The prop: a crate beside the creature, in the file but not skinned or parented to the rig.
    me = bpy.data.meshes.new("Crate_mesh")
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=0.12, matrix=Matrix.Translation(P(0.34, 0.0, 0.06)))
    bm.to_mesh(me)
    bm.free()
    mat = bpy.data.materials.new("crate_wood")
    mat.use_nodes = True
    mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.6, 0.45, 0.2, 1)
    me.materials.append(mat)
    crate = bpy.data.objects.new("Crate", me)
    bpy.context.scene.collection.objects.link(crate)


def add_ik(arm_obj, bone, target, pole, names):
    """An IK constraint on the tarsus with a pole target. The pole angle is searched so the solved
    rest pose equals the bind pose (exported clips sample the constrained pose)."""
    pb = arm_obj.pose.bones[bone]
    c = pb.constraints.new("IK")
    c.target = arm_obj
    c.subtarget = target
    c.pole_target = arm_obj
    c.pole_subtarget = pole
    c.chain_count = 3
    layer = bpy.context.view_layer

    def error():
        layer.update()
        return sum(abs(x) for n in names
                   for row in (arm_obj.pose.bones[n].matrix - arm_obj.data.bones[n].matrix_local)
                   for x in row)

    best = None
    for deg in range(-180, 180, 5):
        c.pole_angle = math.radians(deg)
        e = error()
        if best is None or e < best[0]:
            best = (e, deg)
    lo = best[1] - 5.0
    for k in range(101):
        deg = lo + 0.1 * k
        c.pole_angle = math.radians(deg)
        e = error()
        if e < best[0]:
            best = (e, deg)
    c.pole_angle = math.radians(best[1])
    if error() > 1e-3:
        raise RuntimeError(f"IK on {bone}: no pole angle keeps the bind pose ({best})")


def export(path):
    scene = bpy.context.scene
    scene.render.fps = FPS
    scene.frame_start = 1
    scene.frame_end = 31
    scene.frame_set(1)  # the idle clips' first key is the bind pose
    bpy.ops.export_scene.gltf(
        filepath=path, export_format="GLB", export_yup=True, export_skins=True,
        export_def_bones=False,  # keep the control bones in the skin: they are the decoys
        export_animations=True, export_force_sampling=True, export_frame_range=True,
        export_materials="EXPORT", export_cameras=False, export_lights=False,
        export_extras=False, export_apply=False)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    out_dir = os.path.abspath(argv[0] if argv else os.path.dirname(os.path.abspath(__file__)))
    os.makedirs(out_dir, exist_ok=True)
    for file_name, build in (("hexapod_cm.glb", hexapod), ("quadruped_tail.glb", quadruped),
                             ("octopod_ik.glb", octopod)):
        bpy.ops.wm.read_factory_settings(use_empty=True)
        build()
        export(os.path.join(out_dir, file_name))
        print("wrote", os.path.join(out_dir, file_name))


main()
