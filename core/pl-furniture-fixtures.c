/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-furniture"
#include "config.h"

#include <math.h>

#include "pl-furniture-parts.h"

/* Storage and fixtures: bookshelf, locker, cabinet, lab bench, staircase. */

static PlVec3 v3 (double x, double y, double z) { return pl_vec3 (x, y, z); }

/* One row of books and binders standing on a shelf at height z, filling
 * 60–75% of the width [x0, x1] from the left, against the back panel at
 * y = back. */
static void
add_book_row (PlMesh *m, PlFurnitureRand *r, double x0, double x1, double z, double back, double max_h)
{
  static const guint8 covers[][4] = {
    { 140, 40, 36, 255 }, { 36, 64, 120, 255 }, { 40, 92, 60, 255 }, { 196, 164, 70, 255 },
    { 90, 60, 110, 255 }, { 210, 206, 196, 255 }, { 30, 30, 34, 255 }, { 170, 90, 40, 255 },
  };
  double fill = x0 + (x1 - x0) * (0.60 + 0.15 * pl_furniture_rand (r));
  double x = x0 + 0.004;
  while (TRUE)
    {
      double w = 0.03 + 0.05 * pl_furniture_rand (r);
      double h = MIN (max_h, 0.20 + 0.10 * pl_furniture_rand (r));
      double d = 0.15 + 0.08 * pl_furniture_rand (r);
      const guint8 *c = covers[(guint) (pl_furniture_rand (r) * G_N_ELEMENTS (covers)) % G_N_ELEMENTS (covers)];
      if (x + w > fill)
        break;
      pl_mesh_add_box (m, v3 (x, back + 0.005, z), v3 (x + w, back + 0.005 + d, z + h), c);
      x += w + 0.001;
    }
}

/* A 90 × 35 × 200 cm open bookshelf: sides, plinth, back, four shelves and
 * three rows of books. */
void
pl_furniture_build_bookshelf (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double hx = 0.45, hy = 0.175, h = 2.0, ply = 0.02;
  for (int k = -1; k <= 1; k += 2)
    pl_mesh_add_box (m, v3 (k < 0 ? -hx : hx - ply, -hy, 0), v3 (k < 0 ? -hx + ply : hx, hy, h - ply), MAT_OAK);
  pl_mesh_add_box (m, v3 (-hx, -hy, h - ply), v3 (hx, hy, h), MAT_OAK);
  pl_mesh_add_box (m, v3 (-hx + ply, -hy + 0.01, 0), v3 (hx - ply, hy - 0.02, 0.08), MAT_OAK);
  pl_mesh_add_box (m, v3 (-hx + ply, -hy, 0.08), v3 (hx - ply, hy, 0.08 + ply), MAT_OAK);
  pl_mesh_add_box (m, v3 (-hx + ply, -hy, 0.08 + ply), v3 (hx - ply, -hy + 0.008, h - ply), MAT_OAK);
  /* Shelves split the height above the bottom board into five bays. */
  const double bay = (h - ply - (0.08 + ply)) / 5;
  for (int i = 1; i < 5; i++)
    {
      double z = 0.08 + ply + i * bay - ply / 2;
      pl_mesh_add_box (m, v3 (-hx + ply, -hy + 0.008, z), v3 (hx - ply, hy - 0.005, z + ply), MAT_OAK);
    }
  PlFurnitureRand r = { 20240613u };
  for (int i = 0; i < 3; i++)
    {
      double z = i == 0 ? 0.08 + ply : 0.08 + ply + i * bay + ply / 2;
      add_book_row (m, &r, -hx + ply, hx - ply, z, -hy + 0.008, bay - ply - 0.04);
    }
  pl_furniture_finish (t, h, hx, hy);
}

/* A steel locker bank, 90 × 50 × 180 cm: three columns of two doors, each
 * door with vent louvres, a latch and a number plate. The body sits back by
 * half the latches' reach so the footprint is centred. */
void
pl_furniture_build_locker (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double hx = 0.45, back = -0.2525, face = 0.2325, h = 1.80;
  pl_mesh_add_box (m, v3 (-hx, back, 0.10), v3 (hx, face, h), MAT_STEEL_PAINT);
  pl_mesh_add_box (m, v3 (-hx + 0.01, back + 0.01, 0), v3 (hx - 0.01, face - 0.03, 0.10), MAT_DARK_METAL);
  const double w = 2 * hx / 3, dh = (h - 0.10) / 2;
  for (int col = 0; col < 3; col++)
    for (int row = 0; row < 2; row++)
      {
        double x0 = -hx + col * w + 0.004, x1 = x0 + w - 0.008;
        double z0 = 0.10 + row * dh + 0.004, z1 = z0 + dh - 0.008;
        double xc = (x0 + x1) / 2;
        pl_mesh_add_box (m, v3 (x0, face, z0), v3 (x1, face + 0.012, z1), MAT_STEEL_PAINT);
        for (int v = 0; v < 2; v++)
          pl_mesh_add_box (m, v3 (xc - 0.09, face + 0.012, z1 - 0.08 - 0.035 * v),
                           v3 (xc + 0.09, face + 0.016, z1 - 0.065 - 0.035 * v), MAT_DARK_METAL);
        pl_mesh_add_box (m, v3 (x1 - 0.05, face + 0.012, (z0 + z1) / 2 - 0.05),
                         v3 (x1 - 0.03, face + 0.02, (z0 + z1) / 2 + 0.05), MAT_CHROME);
        pl_mesh_add_box (m, v3 (xc - 0.03, face + 0.012, z1 - 0.16), v3 (xc + 0.03, face + 0.014, z1 - 0.13),
                         MAT_PLASTIC_WHT);
      }
  pl_furniture_finish (t, h, hx, face);
}

/* A low two-door cupboard, 100 × 45 × 80 cm, whose top takes a printer or
 * a plant: carcass on a plinth, an overhanging top, panelled doors. */
void
pl_furniture_build_cabinet (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double hx = 0.5, hy = 0.225, h = 0.80, face = 0.19;
  pl_mesh_add_chamfer_box (m, v3 (-hx, -hy, h - 0.025), v3 (hx, hy, h), 0.004, MAT_WALNUT);
  pl_mesh_add_box (m, v3 (-hx + 0.01, -hy + 0.005, 0.08), v3 (hx - 0.01, face, h - 0.025), MAT_WALNUT);
  pl_mesh_add_box (m, v3 (-hx + 0.04, -hy + 0.03, 0), v3 (hx - 0.04, face - 0.04, 0.08), MAT_DARK_METAL);
  for (int k = -1; k <= 1; k += 2)
    {
      double x0 = k < 0 ? -hx + 0.012 : 0.002, x1 = k < 0 ? -0.002 : hx - 0.012;
      pl_mesh_add_box (m, v3 (x0, face, 0.09), v3 (x1, face + 0.008, h - 0.035), MAT_WALNUT);
      pl_mesh_add_box (m, v3 (x0 + 0.05, face + 0.008, 0.14), v3 (x1 - 0.05, face + 0.014, h - 0.085), MAT_OAK);
      pl_furniture_bar_handle (m, v3 (k * 0.04, face + 0.008, 0.55), 0.14, TRUE, MAT_CHROME);
    }
  pl_furniture_finish (t, h, hx - 0.006, hy - 0.006);
}

/* A 180 × 75 cm laboratory bench: resin worktop at 90 cm over two double
 * cupboards, an upstand at the back carrying two gas taps. The top surface
 * stops short of the upstand and the taps' reach. */
void
pl_furniture_build_lab_bench (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  const double hx = 0.9, hy = 0.375, top = 0.90, face = 0.30;
  pl_mesh_add_chamfer_box (m, v3 (-hx, -hy, top - 0.03), v3 (hx, hy, top), 0.004, MAT_RESIN);
  pl_mesh_add_box (m, v3 (-hx, -hy, top), v3 (hx, -hy + 0.02, top + 0.12), MAT_RESIN);
  pl_mesh_add_box (m, v3 (-hx + 0.02, -hy + 0.02, 0.10), v3 (hx - 0.02, face, top - 0.03), MAT_MELAMINE);
  pl_mesh_add_box (m, v3 (-hx + 0.05, -hy + 0.05, 0), v3 (hx - 0.05, face - 0.05, 0.10), MAT_DARK_METAL);
  for (int i = 0; i < 4; i++)
    {
      double w = (2 * hx - 0.04) / 4, x0 = -hx + 0.02 + i * w + 0.003, x1 = x0 + w - 0.006;
      pl_mesh_add_box (m, v3 (x0, face, 0.11), v3 (x1, face + 0.018, top - 0.04), MAT_STEEL_PAINT);
      pl_furniture_bar_handle (m, v3 (i & 1 ? x0 + 0.04 : x1 - 0.04, face + 0.018, 0.70), 0.12, TRUE, MAT_CHROME);
    }
  /* Gas taps: a pipe out of the upstand, a valve body and a lever. */
  for (int k = -1; k <= 1; k += 2)
    {
      double x = 0.45 * k, y = -hy + 0.02, z = top + 0.07;
      pl_mesh_add_hcylinder (m, v3 (x, y + 0.015, z), 1, 0.03, 0.01, 8, MAT_CHROME);
      pl_mesh_add_cylinder (m, x, y + 0.03, z - 0.035, z + 0.02, 0.008, 0.008, 8, MAT_CHROME);
      pl_mesh_add_box (m, v3 (x - 0.04, y + 0.022, z + 0.02), v3 (x + 0.005, y + 0.038, z + 0.028), MAT_FABRIC_RED);
    }
  pl_furniture_finish (t, top, hx - 0.02, 0.29);
}

/* A straight concrete flight rising one storey: 20 risers of 17.5 cm and
 * treads of 22.5 cm (3.5 m over a 4.5 m run, 2R + G = 57.5 cm), 1.2 m wide
 * including the steel stringers. The foot of the flight is at +y, the top
 * step at −y ends flush with the upper floor at z = 3.5 (the generator
 * scales z to the storey height). A handrail on each stringer follows the
 * pitch 90 cm above the nosings until it meets the 3.5 m ceiling of the
 * storey box; nothing rises above the top step. */
void
pl_furniture_build_staircase (PlFurnitureType *t)
{
  PlMesh *m = &t->mesh;
  enum { RISERS = 20 };
  const double run = 4.5, rise = 3.5 / RISERS, going = run / RISERS, hy = run / 2;
  const double hx = 0.6, stringer = 0.05, slope = rise / going;
  /* Side profile in (y, z): the sawtooth of steps over a sloping soffit 15 cm
   * thick perpendicular to the pitch (19 cm measured vertically). */
  const double drop = 0.15 * sqrt (1 + slope * slope);
  PlVec2 flight[2 * RISERS + 3];
  guint n = 0;
  flight[n++] = pl_vec2 (hy - drop / slope, 0);
  flight[n++] = pl_vec2 (hy, 0);
  for (int k = 1; k <= RISERS; k++)
    {
      double y = hy - (k - 1) * going;
      flight[n++] = pl_vec2 (y, k * rise);
      flight[n++] = pl_vec2 (k == RISERS ? -hy : y - going, k * rise);
    }
  flight[n++] = pl_vec2 (-hy, 3.5 - drop);
  pl_mesh_add_prism (m, flight, n, 0, -hx + stringer, hx - stringer, MAT_CONCRETE);
  /* Stringers: a band along the pitch from 28 cm below to 30 cm above the
   * line of the inner step corners, cut to the floor, the top and the ends. */
  const double below = 0.28, above = 0.30;
  const PlVec2 band[6] = {
    { hy - below / slope, 0 }, { hy, 0 }, { hy, above },
    { hy - (3.5 - above) / slope, 3.5 }, { -hy, 3.5 }, { -hy, 3.5 - below },
  };
  for (int k = -1; k <= 1; k += 2)
    pl_mesh_add_prism (m, band, 6, 0, k < 0 ? -hx : hx - stringer, k < 0 ? -hx + stringer : hx, MAT_DARK_METAL);
  /* Handrails: posts from the stringer tops to a round rail 0.9 m above the
   * nosings, ending where the rail would leave the storey. */
  const double rail_r = 0.025, rail_over_nosing = 0.90;
  double y_bottom = hy - 0.15;
  double y_top = hy - (3.5 - rail_r - rise - rail_over_nosing) / slope;
  for (int k = -1; k <= 1; k += 2)
    {
      double x = k * (hx - stringer / 2);
      PlVec3 a = v3 (x, y_bottom, slope * (hy - y_bottom) + rise + rail_over_nosing);
      PlVec3 b = v3 (x, y_top, slope * (hy - y_top) + rise + rail_over_nosing);
      pl_mesh_add_strut (m, a, b, rail_r, 8, MAT_OAK);
      for (int i = 0; i < 4; i++)
        {
          double y = y_bottom + (y_top - y_bottom) * i / 3;
          double z_rail = slope * (hy - y) + rise + rail_over_nosing;
          pl_mesh_add_strut (m, v3 (x, y, slope * (hy - y) + above - 0.01), v3 (x, y, z_rail - 0.01), 0.018, 6,
                             MAT_DARK_METAL);
        }
    }
  pl_furniture_finish (t, 0, 0, 0);
}
