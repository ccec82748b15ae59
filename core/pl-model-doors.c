/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-model-doors.c: door leaves, posed by their open state. */
#define G_LOG_DOMAIN "pl-model"
#include "config.h"

#include <math.h>

#include "pl-model-private.h"

static const guint8 leaf_rgba[4] = { 150, 104, 62, 255 };
static const guint8 handle_rgba[4] = { 170, 172, 178, 255 };

/* Door leaf: thickness, gap at each side and at the top, gap above the floor (m). */
#define LEAF_THICKNESS 0.04
#define LEAF_GAP       0.005
#define LEAF_FLOOR_GAP 0.01
/* A closed leaf instead overlaps the jambs and the lintel by this much and
 * meets the floor: a closed door is a portal that blocks sight, so the model
 * must not leave slits that the GPU (and the pixel reference) could see through. */
#define LEAF_STOP      0.01

/* The frame a door leaf is built in: points are pivot + A·α + C·γ (+ z),
 * α along the leaf from the hinge, γ across it (0 is the face on the swing
 * side, -LEAF_THICKNESS the other). */
typedef struct { PlVec2 pivot, A, C; double z0; } LeafFrame;

static PlVec3
leaf_point (const LeafFrame *f, double a, double g, double z)
{
  return pl_vec3 (f->pivot.x + f->A.x * a + f->C.x * g, f->pivot.y + f->A.y * a + f->C.y * g, f->z0 + z);
}

/* A box in the leaf frame, each face wound counter-clockwise seen from
 * outside whatever the frame's handedness. */
static void
leaf_box (PlMesh *m, const LeafFrame *f, double a0, double a1, double g0, double g1,
          double z0, double z1, const guint8 rgba[4])
{
  const double ab[2] = { a0, a1 }, gb[2] = { g0, g1 }, zb[2] = { z0, z1 };
  PlVec3 c = leaf_point (f, (a0 + a1) / 2, (g0 + g1) / 2, (z0 + z1) / 2);
  for (int axis = 0; axis < 3; axis++)
    for (int side = 0; side < 2; side++)
      {
        PlVec3 p[4];
        for (int k = 0; k < 4; k++)
          {
            /* Walk the face's corners in a cycle over the two free axes. */
            int i = (k == 1 || k == 2), j = (k >= 2);
            int co[3];
            co[axis] = side;
            co[(axis + 1) % 3] = i;
            co[(axis + 2) % 3] = j;
            p[k] = leaf_point (f, ab[co[0]], gb[co[1]], zb[co[2]]);
          }
        PlVec3 n = pl_vec3_cross (pl_vec3_sub (p[1], p[0]), pl_vec3_sub (p[2], p[0]));
        PlVec3 out = pl_vec3_sub (p[0], c);
        if (pl_vec3_dot (n, out) < 0)
          pl_mesh_add_quad (m, p[0], p[3], p[2], p[1], rgba);
        else
          pl_mesh_add_quad (m, p[0], p[1], p[2], p[3], rgba);
      }
}

/* Appends the leaf of door `opening` posed by its open state: a slab the
 * opening's width less the gaps when open (more than the opening, see
 * LEAF_STOP, when closed), LEAF_THICKNESS thick, centred in the wall when
 * closed, swung 90° about the hinge to the swing side when open, with a
 * lever handle on each face near the free edge. The triangle and vertex
 * counts depend only on the opening existing, never on its state. Returns
 * FALSE (appending nothing) for windows and openings on no wall. */
gboolean
_pl_model_add_door_leaf (PlMesh *m, const PlScene *s, guint opening)
{
  const PlOpening *op = &s->openings.v[opening];
  if (op->kind != PL_OPENING_DOOR || op->wall >= s->walls.n)
    return FALSE;
  const PlWall *w = &s->walls.v[op->wall];
  PlVec2 d = pl_vec2_sub (w->b, w->a);
  double len = sqrt (pl_vec2_dot (d, d));
  if (!(len > 0) || w->storey >= s->storeys.n)
    return FALSE;
  d = pl_vec2_scale (d, 1.0 / len);
  PlVec2 n = pl_vec2 (-d.y, d.x);
  double u0 = CLAMP (op->offset, 0, len), u1 = CLAMP (op->offset + op->width, u0, len);
  double head = CLAMP (op->head, 0, w->height);
  double gap = op->open ? LEAF_GAP : -LEAF_STOP;
  double floor_gap = op->open ? LEAF_FLOOR_GAP : 0;
  double width = MAX (u1 - u0 - 2 * gap, 0);
  double e = op->hinge == PL_HINGE_END ? -1 : 1, sw = op->swing < 0 ? -1 : 1;
  double uh = (op->hinge == PL_HINGE_END ? u1 : u0) + e * gap;

  LeafFrame f;
  f.pivot = pl_vec2_add (pl_vec2_add (w->a, pl_vec2_scale (d, uh)), pl_vec2_scale (n, sw * LEAF_THICKNESS / 2));
  f.z0 = pl_scene_floor_z (s, w->storey);
  if (op->open)
    {
      f.A = pl_vec2_scale (n, sw);
      f.C = pl_vec2_scale (d, -e);
    }
  else
    {
      f.A = pl_vec2_scale (d, e);
      f.C = pl_vec2_scale (n, sw);
    }
  double zt = MAX (MIN (head - gap, w->height), LEAF_FLOOR_GAP);
  leaf_box (m, &f, 0, width, -LEAF_THICKNESS, 0, floor_gap, zt, leaf_rgba);

  /* Handle: rose, neck and lever on each face, levers pointing at the hinge. */
  double ah = width - MIN (0.07, width / 4), ll = MIN (0.12, width / 2);
  double zh = MIN (1.0, head / 2);
  for (int face = 0; face < 2; face++)
    {
      double g0 = face ? -LEAF_THICKNESS : 0, sg = face ? -1 : 1;
#define SPAN(t0, t1) MIN (g0 + sg * (t0), g0 + sg * (t1)), MAX (g0 + sg * (t0), g0 + sg * (t1))
      leaf_box (m, &f, ah - 0.025, ah + 0.025, SPAN (0, 0.01), zh - 0.04, zh + 0.04, handle_rgba);
      leaf_box (m, &f, ah - 0.008, ah + 0.008, SPAN (0.01, 0.04), zh - 0.008, zh + 0.008, handle_rgba);
      leaf_box (m, &f, ah - ll, ah + 0.01, SPAN (0.04, 0.056), zh - 0.01, zh + 0.01, handle_rgba);
#undef SPAN
    }
  return TRUE;
}
