/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-furniture"
#include "config.h"

#include <math.h>

#include "pl-furniture-parts.h"

/* The catalog table. Names are stored in scene files and never change;
 * labels are English display names. The groups' builders live in
 * pl-furniture-office.c, pl-furniture-home.c and pl-furniture-fixtures.c. */
static const PlFurnitureSpec specs[] = {
  { "desk",           "Desk",           pl_furniture_build_desk },
  { "office-chair",   "Office chair",   pl_furniture_build_office_chair },
  { "chair",          "Chair",          pl_furniture_build_chair },
  { "table",          "Meeting table",  pl_furniture_build_table },
  { "bookshelf",      "Bookshelf",      pl_furniture_build_bookshelf },
  { "filing-cabinet", "Filing cabinet", pl_furniture_build_filing_cabinet },
  { "sofa",           "Sofa",           pl_furniture_build_sofa },
  { "bed",            "Bed",            pl_furniture_build_bed },
  { "computer",       "Computer",       pl_furniture_build_computer },
  { "plant",          "Plant",          pl_furniture_build_plant },
  { "floor-lamp",     "Floor lamp",     pl_furniture_build_floor_lamp },
  { "whiteboard",     "Whiteboard",     pl_furniture_build_whiteboard },
  { "lab-bench",      "Lab bench",      pl_furniture_build_lab_bench },
  { "locker",         "Locker",         pl_furniture_build_locker },
  { "cabinet",        "Cabinet",        pl_furniture_build_cabinet },
  { "coat-rack",      "Coat rack",      pl_furniture_build_coat_rack },
  { "bin",            "Waste bin",      pl_furniture_build_bin },
  { "printer",        "Printer",        pl_furniture_build_printer },
  { "staircase",      "Staircase",      pl_furniture_build_staircase },
  { "armchair",       "Armchair",       pl_furniture_build_armchair },
  { "coffee-table",   "Coffee table",   pl_furniture_build_coffee_table },
  { "desk-lamp",      "Desk lamp",      pl_furniture_build_desk_lamp },
};

const PlFurnitureSpec *
pl_furniture_specs (guint *n)
{
  *n = G_N_ELEMENTS (specs);
  return specs;
}

void
pl_furniture_finish (PlFurnitureType *t, double top_height, double top_hx, double top_hy)
{
  PlBox3 b = pl_mesh_bounds (&t->mesh);
  /* Parts such as a reclined backrest or a tower beside a monitor make
   * footprints lopsided by a few centimetres: slide the mesh so its
   * footprint is centred, as the catalog promises. */
  float cx = (float) ((b.min.x + b.max.x) / 2), cy = (float) ((b.min.y + b.max.y) / 2);
  if (cx != 0 || cy != 0)
    {
      for (guint i = 0; i < t->mesh.vertices.n; i++)
        {
          t->mesh.vertices.v[i].position[0] -= cx;
          t->mesh.vertices.v[i].position[1] -= cy;
        }
      b = pl_mesh_bounds (&t->mesh);
    }
  t->half_extent = pl_vec2 (MAX (-b.min.x, b.max.x), MAX (-b.min.y, b.max.y));
  t->height = b.max.z;
  t->top_height = top_height;
  t->top_half_extent = pl_vec2 (top_hx, top_hy);
}

void
pl_furniture_append_pitched (PlMesh *m, const PlMesh *part, double angle, PlVec3 pivot)
{
  double c = cos (angle), s = sin (angle);
  /* p' = pivot + Rx(angle) (p − pivot): y' = y c − z s, z' = y s + z c. */
  const double a[3][4] = {
    { 1, 0, 0, 0 },
    { 0, c, -s, pivot.y - c * pivot.y + s * pivot.z },
    { 0, s, c, pivot.z - s * pivot.y - c * pivot.z },
  };
  pl_mesh_append_affine (m, part, a);
}

void
pl_furniture_bar_handle (PlMesh *m, PlVec3 at, double length, gboolean vertical, const guint8 rgba[4])
{
  const double proud = 0.03, r = 0.006, post = 0.006;
  double off = length / 2 - 0.012;
  for (int k = -1; k <= 1; k += 2)
    {
      double dx = vertical ? 0 : k * off, dz = vertical ? k * off : 0;
      pl_mesh_add_box (m, pl_vec3 (at.x + dx - post, at.y, at.z + dz - post),
                       pl_vec3 (at.x + dx + post, at.y + proud - r, at.z + dz + post), rgba);
    }
  PlVec3 c = pl_vec3 (at.x, at.y + proud - r, at.z);
  if (vertical)
    pl_mesh_add_strut (m, pl_vec3 (c.x, c.y, c.z - length / 2), pl_vec3 (c.x, c.y, c.z + length / 2), r, 6, rgba);
  else
    pl_mesh_add_hcylinder (m, c, 0, length, r, 6, rgba);
}

/* Appends the triangle a, b, c facing away from `inside`. */
static void
tri_out (PlMesh *m, PlVec3 a, PlVec3 b, PlVec3 c, PlVec3 inside, const guint8 rgba[4])
{
  PlVec3 n = pl_vec3_cross (pl_vec3_sub (b, a), pl_vec3_sub (c, a));
  PlVec3 g = pl_vec3_scale (pl_vec3_add (pl_vec3_add (a, b), c), 1.0 / 3);
  if (pl_vec3_dot (n, pl_vec3_sub (g, inside)) < 0)
    pl_mesh_add_triangle (m, a, c, b, rgba);
  else
    pl_mesh_add_triangle (m, a, b, c, rgba);
}

void
pl_furniture_leaf (PlMesh *m, PlVec3 base, double yaw, double rise, double length, double width,
                   const guint8 rgba[4])
{
  const double thick = 0.0025;
  PlVec3 d = pl_vec3 (cos (yaw) * cos (rise), sin (yaw) * cos (rise), sin (rise));
  PlVec3 side = pl_vec3 (-sin (yaw), cos (yaw), 0);
  PlVec3 up = pl_vec3_cross (d, side);          /* unit: d and side are orthonormal */
  /* The widest point sits 40% along, as on most broad leaves. */
  PlVec3 mid = pl_vec3_add (base, pl_vec3_scale (d, 0.4 * length));
  PlVec3 ring[4] = {
    base,
    pl_vec3_add (mid, pl_vec3_scale (side, width / 2)),
    pl_vec3_add (base, pl_vec3_scale (d, length)),
    pl_vec3_sub (mid, pl_vec3_scale (side, width / 2)),
  };
  PlVec3 apex[2] = { pl_vec3_add (mid, pl_vec3_scale (up, thick)), pl_vec3_sub (mid, pl_vec3_scale (up, thick)) };
  /* Convex about `mid`, so facing away from it is facing outward. */
  for (int s = 0; s < 2; s++)
    for (int i = 0; i < 4; i++)
      tri_out (m, apex[s], ring[i], ring[(i + 1) % 4], mid, rgba);
}

double
pl_furniture_rand (PlFurnitureRand *r)
{
  /* Numerical Recipes' LCG; the top 24 bits are the well-mixed ones. */
  r->s = r->s * 1664525u + 1013904223u;
  return (r->s >> 8) / 16777216.0;
}
