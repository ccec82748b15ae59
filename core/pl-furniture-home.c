/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-furniture"
#include "config.h"

#include <math.h>

#include "pl-furniture-parts.h"

/* Soft furnishings and small items: sofa, armchair, coffee table, bed,
 * plant, floor lamp, desk lamp, coat rack, waste bin. Round items use even segment counts so their footprints are
 * symmetric about both axes. */

static PlVec3 v3 (double x, double y, double z) { return pl_vec3 (x, y, z); }

/* An upholstered seat of `seats` cushions between two padded arms: frame,
 * arms, back, seat cushions and reclined back cushions on four short feet.
 * hx is the half width over the arms, 12 cm each; the depth is 90 cm. */
static void
add_upholstered (PlMesh *m, double hx, int seats, const guint8 frame[4], const guint8 cushion[4])
{
  const double hy = 0.45, inner = hx - 0.18;
  pl_mesh_add_box (m, v3 (-inner, -hy + 0.02, 0.10), v3 (inner, hy - 0.04, 0.38), frame);
  for (int k = -1; k <= 1; k += 2)
    pl_mesh_add_chamfer_box (m, v3 (k < 0 ? -hx : inner, -hy, 0.10), v3 (k < 0 ? -inner : hx, hy, 0.64), 0.04, frame);
  pl_mesh_add_chamfer_box (m, v3 (-inner, -hy, 0.10), v3 (inner, -hy + 0.20, 0.84), 0.04, frame);
  double w = 2 * inner / seats;
  PlMesh backs = { 0 };
  for (int i = 0; i < seats; i++)
    {
      double x0 = -inner + i * w + 0.005, x1 = x0 + w - 0.01;
      pl_mesh_add_chamfer_box (m, v3 (x0, -hy + 0.20, 0.38), v3 (x1, hy - 0.01, 0.52), 0.045, cushion);
      pl_mesh_add_chamfer_box (&backs, v3 (x0, -hy + 0.20, 0.52), v3 (x1, -hy + 0.38, 0.80), 0.05, cushion);
    }
  pl_furniture_append_pitched (m, &backs, 10 * G_PI / 180, v3 (0, -hy + 0.20, 0.52));
  pl_mesh_clear (&backs);
  for (int i = 0; i < 4; i++)
    pl_mesh_add_cylinder (m, (i & 1 ? 1 : -1) * (hx - 0.08), i & 2 ? 0.37 : -0.37, 0, 0.10, 0.022, 0.028, 6,
                          MAT_WALNUT);
}

/* A three-seat sofa, 200 × 90 cm. */
void
pl_furniture_build_sofa (PlFurnitureType *t)
{
  add_upholstered (&t->mesh, 1.0, 3, MAT_FABRIC_GREY, MAT_FABRIC_BLUE);
  pl_furniture_finish (t, 0, 0, 0);
}

/* A lounge armchair, 84 × 90 cm, the sofa's single-seat sibling. */
void
pl_furniture_build_armchair (PlFurnitureType *t)
{
  add_upholstered (&t->mesh, 0.42, 1, MAT_FABRIC_GREY, MAT_FABRIC_RED);
  pl_furniture_finish (t, 0, 0, 0);
}

/* A 110 × 60 cm coffee table at 45 cm: walnut top, a magazine shelf below,
 * four tapered steel legs. */
void
pl_furniture_build_coffee_table (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double hx = 0.55, hy = 0.30, top = 0.45;
  pl_mesh_add_chamfer_box (m, v3 (-hx, -hy, top - 0.03), v3 (hx, hy, top), 0.008, MAT_WALNUT);
  pl_mesh_add_box (m, v3 (-hx + 0.05, -hy + 0.05, 0.12), v3 (hx - 0.05, hy - 0.05, 0.14), MAT_WALNUT);
  for (int i = 0; i < 4; i++)
    pl_mesh_add_cylinder (m, (i & 1 ? 1 : -1) * (hx - 0.05), (i & 2 ? 1 : -1) * (hy - 0.05), 0, top - 0.03,
                          0.016, 0.024, 12, MAT_DARK_METAL);
  pl_furniture_finish (t, top, hx - 0.01, hy - 0.01);
}

/* A single bed, 98 × 208 cm, its foot at +y: headboard and footboard with
 * their legs, side rails, slatted base, mattress, pillow and duvet. */
void
pl_furniture_build_bed (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double hx = 0.49, hy = 1.04, board = 0.035;
  pl_mesh_add_chamfer_box (m, v3 (-hx, -hy, 0), v3 (hx, -hy + board, 0.95), 0.012, MAT_OAK);
  pl_mesh_add_chamfer_box (m, v3 (-hx, hy - board, 0), v3 (hx, hy, 0.52), 0.012, MAT_OAK);
  for (int k = -1; k <= 1; k += 2)
    pl_mesh_add_box (m, v3 (k < 0 ? -hx + 0.005 : hx - 0.03, -hy + board, 0.18),
                     v3 (k < 0 ? -hx + 0.03 : hx - 0.005, hy - board, 0.34), MAT_OAK);
  pl_mesh_add_box (m, v3 (-hx + 0.03, -hy + board, 0.26), v3 (hx - 0.03, hy - board, 0.29), MAT_BEECH);
  pl_mesh_add_chamfer_box (m, v3 (-0.45, -hy + board + 0.005, 0.29), v3 (0.45, hy - board - 0.005, 0.50), 0.03,
                           MAT_LINEN);
  pl_mesh_add_chamfer_box (m, v3 (-0.30, -0.995, 0.50), v3 (0.30, -0.62, 0.62), 0.05, MAT_LINEN);
  pl_mesh_add_chamfer_box (m, v3 (-0.47, -0.55, 0.36), v3 (0.47, hy - board - 0.002, 0.545), 0.025, MAT_DUVET);
  pl_furniture_finish (t, 0, 0, 0);
}

/* A floor plant: a terracotta pot with soil, a stem, and pairs of opposite
 * leaves (decussate, as on a ficus or a rubber plant), wider and drooping
 * lower down, smaller and rising near the top. */
void
pl_furniture_build_plant (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  /* Flared wall, rolled rim, and down the inside to the soil. */
  const PlVec2 pot[] = { { 0.12, 0 }, { 0.165, 0.31 }, { 0.18, 0.33 }, { 0.18, 0.35 }, { 0.165, 0.35 },
                         { 0.155, 0.30 } };
  pl_mesh_add_lathe (m, v3 (0, 0, 0), pot, G_N_ELEMENTS (pot), FALSE, 16, MAT_TERRACOTTA);
  pl_mesh_add_cylinder (m, 0, 0, 0.295, 0.315, 0.156, 0.158, 12, MAT_SOIL);
  const double top = 1.25;
  pl_mesh_add_cylinder (m, 0, 0, 0.31, top - 0.05, 0.014, 0.008, 6, MAT_STEM);
  const int pairs = 11;
  for (int i = 0; i < pairs; i++)
    {
      double f = (double) i / (pairs - 1);            /* 0 at the bottom pair, 1 at the top */
      double z = 0.50 + f * (top - 0.62);
      double yaw = i * (G_PI / 2 + 0.21);
      double len = 0.30 - 0.13 * f, wid = 0.12 - 0.05 * f;
      double rise = -0.25 + 0.75 * f;
      for (int s = 0; s < 2; s++)
        pl_furniture_leaf (m, v3 (0, 0, z), yaw + s * G_PI, rise, len, wid, (i + s) & 1 ? MAT_LEAF : MAT_LEAF_DARK);
    }
  /* A rising leaf at the very top. */
  pl_furniture_leaf (m, v3 (0, 0, top - 0.06), 0.4, 1.2, 0.08, 0.05, MAT_LEAF);
  pl_furniture_leaf (m, v3 (0, 0, top - 0.06), 0.4 + G_PI, 1.2, 0.08, 0.05, MAT_LEAF);
  pl_furniture_finish (t, 0, 0, 0);
}

/* A floor lamp: weighted base, pole with a switch, lamp holder, bulb and a
 * conical fabric shade (a hollow ring section, open at top and bottom). */
void
pl_furniture_build_floor_lamp (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const PlVec2 base[] = { { 0.16, 0 }, { 0.16, 0.015 }, { 0.12, 0.035 }, { 0.025, 0.042 } };
  pl_mesh_add_lathe (m, v3 (0, 0, 0), base, G_N_ELEMENTS (base), FALSE, 16, MAT_DARK_METAL);
  pl_mesh_add_cylinder (m, 0, 0, 0.042, 1.44, 0.012, 0.012, 8, MAT_CHROME);
  pl_mesh_add_box (m, v3 (-0.015, 0.008, 0.95), v3 (0.015, 0.03, 1.00), MAT_PLASTIC_BLK);
  pl_mesh_add_cylinder (m, 0, 0, 1.40, 1.48, 0.022, 0.02, 8, MAT_PLASTIC_BLK);
  pl_mesh_add_sphere (m, v3 (0, 0, 1.52), 0.042, 8, 5, MAT_BULB);
  const PlVec2 shade[4] = { { 0.20, 1.40 }, { 0.13, 1.72 }, { 0.125, 1.72 }, { 0.195, 1.40 } };
  pl_mesh_add_lathe (m, v3 (0, 0, 0), shade, 4, TRUE, 16, MAT_SHADE);
  /* Three wire spokes hold the shade on the lamp holder. */
  for (int i = 0; i < 3; i++)
    {
      double a = i * 2 * G_PI / 3 + G_PI / 2;
      pl_mesh_add_strut (m, v3 (0.02 * cos (a), 0.02 * sin (a), 1.46), v3 (0.15 * cos (a), 0.15 * sin (a), 1.62),
                         0.003, 4, MAT_CHROME);
    }
  pl_furniture_finish (t, 0, 0, 0);
}

/* An articulated desk lamp: weighted base, two arms meeting at an elbow,
 * and a conical shade with its bulb hanging over the front. */
void
pl_furniture_build_desk_lamp (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const PlVec2 base[] = { { 0.08, 0 }, { 0.08, 0.012 }, { 0.05, 0.03 }, { 0.015, 0.034 } };
  pl_mesh_add_lathe (m, v3 (0, 0, 0), base, G_N_ELEMENTS (base), FALSE, 16, MAT_DARK_METAL);
  PlVec3 foot = v3 (0, 0, 0.03), elbow = v3 (0, -0.07, 0.33), head = v3 (0, 0.15, 0.42);
  pl_mesh_add_strut (m, foot, elbow, 0.008, 6, MAT_FABRIC_RED);
  pl_mesh_add_sphere (m, elbow, 0.016, 8, 4, MAT_DARK_METAL);
  pl_mesh_add_strut (m, elbow, head, 0.007, 6, MAT_FABRIC_RED);
  pl_mesh_add_cylinder (m, head.x, head.y, head.z - 0.02, head.z + 0.015, 0.022, 0.014, 8, MAT_DARK_METAL);
  /* The shade: a ring section flaring downward from the cap. */
  const PlVec2 shade[4] = { { 0.025, -0.02 }, { 0.075, -0.10 }, { 0.071, -0.10 }, { 0.021, -0.018 } };
  pl_mesh_add_lathe (m, head, shade, 4, TRUE, 16, MAT_FABRIC_RED);
  pl_mesh_add_sphere (m, v3 (head.x, head.y, head.z - 0.05), 0.022, 6, 4, MAT_BULB);
  pl_furniture_finish (t, 0, 0, 0);
}

/* A coat stand: domed base, pole, six upswept hooks with ball ends, and a
 * finial on top. */
void
pl_furniture_build_coat_rack (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const PlVec2 base[] = { { 0.22, 0 }, { 0.22, 0.02 }, { 0.06, 0.055 } };
  pl_mesh_add_lathe (m, v3 (0, 0, 0), base, G_N_ELEMENTS (base), FALSE, 16, MAT_WALNUT);
  pl_mesh_add_cylinder (m, 0, 0, 0.055, 1.74, 0.022, 0.018, 10, MAT_WALNUT);
  pl_mesh_add_sphere (m, v3 (0, 0, 1.765), 0.035, 8, 4, MAT_WALNUT);
  for (int i = 0; i < 6; i++)
    {
      double a = i * G_PI / 3, c = cos (a), s = sin (a);
      double z = i & 1 ? 1.52 : 1.62, reach = i & 1 ? 0.13 : 0.17;
      PlVec3 tip = v3 (reach * c, reach * s, z + 0.09);
      pl_mesh_add_strut (m, v3 (0.012 * c, 0.012 * s, z), tip, 0.008, 6, MAT_CHROME);
      pl_mesh_add_sphere (m, tip, 0.014, 6, 3, MAT_CHROME);
    }
  pl_furniture_finish (t, 0, 0, 0);
}

/* A plastic waste-paper bin: a tapered cup with a rolled rim and a floor. */
void
pl_furniture_build_bin (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  /* Outer wall up to the rim bead, over it, and down the inside to the floor. */
  const PlVec2 cup[] = { { 0, 0 }, { 0.13, 0 }, { 0.16, 0.32 }, { 0.168, 0.328 }, { 0.168, 0.345 },
                         { 0.152, 0.345 }, { 0.124, 0.012 }, { 0, 0.012 } };
  pl_mesh_add_lathe (m, v3 (0, 0, 0), cup, G_N_ELEMENTS (cup), FALSE, 16, MAT_PLASTIC_GREY);
  pl_furniture_finish (t, 0, 0, 0);
}
