/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-furniture"
#include "config.h"

#include "pl-furniture.h"

static const guint8 wood[4] = { 150, 110, 70, 255 };
static const guint8 metal[4] = { 90, 90, 100, 255 };

static void
finish (PlFurnitureType *t, double top_height, double top_hx, double top_hy)
{
  PlBox3 b = pl_mesh_bounds (&t->mesh);
  t->half_extent = pl_vec2 (MAX (-b.min.x, b.max.x), MAX (-b.min.y, b.max.y));
  t->height = b.max.z;
  t->top_height = top_height;
  t->top_half_extent = pl_vec2 (top_hx, top_hy);
}

static void
build_desk (PlFurnitureType *t)
{
  pl_mesh_add_box (&t->mesh, pl_vec3 (-0.8, -0.4, 0.70), pl_vec3 (0.8, 0.4, 0.74), wood);
  for (int i = 0; i < 4; i++)
    {
      double x = i & 1 ? 0.74 : -0.74, y = i & 2 ? 0.34 : -0.34;
      pl_mesh_add_cylinder (&t->mesh, x, y, 0, 0.70, 0.025, 0.025, 8, metal);
    }
  finish (t, 0.74, 0.8, 0.4);
}

static const PlFurnitureSpec specs[] = {
  { "desk", "Desk", build_desk },
};

const PlFurnitureSpec *
pl_furniture_specs (guint *n)
{
  *n = G_N_ELEMENTS (specs);
  return specs;
}
