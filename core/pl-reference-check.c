/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-reference-check.c: a culler's visible set against the truth of the
 * same view (pl_reference_check), and the views of verify and of the
 * property tests (see pl-reference.h). */
#define G_LOG_DOMAIN "pl-reference"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-reference-private.h"
#include "pl-geom.h"

/* ---- comparison ---- */

void
pl_reference_check (PlReference *ref, const PlReferenceResult *truth, const PlVisibleSet *set,
                    PlReferenceCheck *out)
{
  const PlModel *m = ref->model;
  guint n_tris = pl_model_n_triangles (m);
  memset (out, 0, sizeof *out);
  out->first_fn_object = out->first_fn_triangle = -1;
  pl_bitset_reset (&ref->poly_objects);
  if (set->polygon_level)
    for (guint k = 0; k < set->polygons.n; k++)
      {
        guint t = set->polygons.v[k];
        if (t >= n_tris)
          continue;
        pl_bitset_set (&ref->poly_bits, t);
        if (m->owners[t].kind == PL_OWNER_OBJECT && m->owners[t].index < ref->poly_objects.n_bits)
          pl_bitset_set (&ref->poly_objects, m->owners[t].index);
      }
  guint n_obj = MIN (m->n_objects, set->objects.n_bits);
  for (guint o = 0; o < n_obj; o++)
    {
      if (pl_bitset_get (&set->objects, o))
        {
          out->drawn_objects++;
          out->drawn_triangles += m->object_tris[o].count;
        }
      else if (o < ref->poly_objects.n_bits && pl_bitset_get (&ref->poly_objects, o))
        out->drawn_objects++;
    }
  if (set->polygon_level)
    out->drawn_triangles += set->polygons.n;
  else
    {
      for (guint c = 0; c < MIN (m->n_cells, set->cells.n_bits); c++)
        if (pl_bitset_get (&set->cells, c))
          out->drawn_triangles += m->cell_tris[c].count;
      for (guint i = 0; i < MIN (m->n_openings, set->doors.n_bits); i++)
        if (pl_bitset_get (&set->doors, i))
          out->drawn_triangles += m->door_tris[i].count;
    }

  out->visible_objects = truth->n_objects;
  out->visible_triangles = truth->triangles.n;
  /* A polygon-level set answers for triangles: an object none of whose
   * triangles is truly visible (its hull meets the region, but every face
   * that does is turned away) needs drawing only at object level. */
  pl_bitset_reset (&ref->truth_tri_objects);
  if (set->polygon_level)
    for (guint k = 0; k < truth->triangles.n; k++)
      {
        PlTriOwner ow = m->owners[truth->triangles.v[k]];
        if (ow.kind == PL_OWNER_OBJECT && ow.index < ref->truth_tri_objects.n_bits)
          pl_bitset_set (&ref->truth_tri_objects, ow.index);
      }
  for (guint o = 0; o < truth->objects.n_bits; o++)
    if (pl_bitset_get (&truth->objects, o) && !pl_reference_set_draws_object (ref, set, o) &&
        (!set->polygon_level || (o < ref->truth_tri_objects.n_bits && pl_bitset_get (&ref->truth_tri_objects, o))))
      {
        if (out->fn_objects++ == 0)
          out->first_fn_object = (gint) o;
      }
  for (guint k = 0; k < truth->triangles.n; k++)
    {
      guint t = truth->triangles.v[k];
      PlTriOwner ow = m->owners[t];
      gboolean drawn = set->polygon_level && pl_bitset_get (&ref->poly_bits, t);
      if (!drawn && ow.kind == PL_OWNER_OBJECT)
        drawn = ow.index < set->objects.n_bits && pl_bitset_get (&set->objects, ow.index);
      else if (!drawn && !set->polygon_level && ow.kind == PL_OWNER_CELL)
        drawn = ow.index < set->cells.n_bits && pl_bitset_get (&set->cells, ow.index);
      else if (!drawn && !set->polygon_level && ow.kind == PL_OWNER_DOOR)
        drawn = ow.index < set->doors.n_bits && pl_bitset_get (&set->doors, ow.index);
      if (!drawn && out->fn_triangles++ == 0)
        out->first_fn_triangle = (gint) t;
    }
  if (set->polygon_level)
    for (guint k = 0; k < set->polygons.n; k++)
      if (set->polygons.v[k] < n_tris)
        pl_bitset_unset (&ref->poly_bits, set->polygons.v[k]);
}

gboolean
pl_reference_set_draws_object (const PlReference *ref, const PlVisibleSet *set, guint o)
{
  if (o < set->objects.n_bits && pl_bitset_get (&set->objects, o))
    return TRUE;
  return set->polygon_level && o < ref->poly_objects.n_bits && pl_bitset_get (&ref->poly_objects, o);
}

/* ---- views ---- */

void
pl_reference_random_view (const PlScene *scene, GRand *rand, PlView *out)
{
  g_return_if_fail (scene->cells.n > 0);
  const PlCell *c = &scene->cells.v[g_rand_int_range (rand, 0, (gint32) scene->cells.n)];
  /* Uniform in a convex polygon: pick a fan triangle by area, then a point in it. */
  double total = 0;
  for (guint k = 1; k + 1 < c->polygon.n; k++)
    total += fabs (pl_vec2_cross (pl_vec2_sub (c->polygon.v[k], c->polygon.v[0]),
                                  pl_vec2_sub (c->polygon.v[k + 1], c->polygon.v[0])));
  double pick = g_rand_double (rand) * total;
  guint k = 1;
  for (; k + 2 < c->polygon.n; k++)
    {
      double a = fabs (pl_vec2_cross (pl_vec2_sub (c->polygon.v[k], c->polygon.v[0]),
                                      pl_vec2_sub (c->polygon.v[k + 1], c->polygon.v[0])));
      if (pick < a)
        break;
      pick -= a;
    }
  double u = g_rand_double (rand), v = g_rand_double (rand);
  if (u + v > 1)
    u = 1 - u, v = 1 - v;
  PlVec2 p0 = c->polygon.v[0];
  PlVec2 p1 = c->polygon.n > 1 ? c->polygon.v[MIN (k, c->polygon.n - 1)] : p0;
  PlVec2 p2 = c->polygon.n > 2 ? c->polygon.v[MIN (k + 1, c->polygon.n - 1)] : p1;
  PlVec2 e = pl_vec2_add (p0, pl_vec2_add (pl_vec2_scale (pl_vec2_sub (p1, p0), u),
                                           pl_vec2_scale (pl_vec2_sub (p2, p0), v)));
  memset (out, 0, sizeof *out);
  out->storey = c->storey;
  out->eye = pl_vec3 (e.x, e.y, pl_scene_floor_z (scene, c->storey) + 1.6);
  out->yaw = g_rand_double_range (rand, 0, 2 * G_PI);
  out->pitch = 0;
  out->fov = G_PI / 3;
  out->aspect = 1.25;
  out->near = 0.05;
  out->far = 1000;
}

void
pl_reference_path_view (const PlScene *scene, const PlPath *path, guint frame, PlView *out)
{
  memset (out, 0, sizeof *out);
  pl_path_sample (path, frame, &out->eye, &out->yaw, &out->pitch);
  out->fov = path->fov;
  out->aspect = 1.25;
  out->near = 0.05;
  out->far = 1000;
  guint best = 0;
  double best_z = -G_MAXDOUBLE;
  for (guint i = 0; i < scene->storeys.n; i++)
    {
      double z = scene->storeys.v[i].elevation;
      if (z <= out->eye.z + 0.5 && z > best_z)
        best = i, best_z = z;
      else if (best_z == -G_MAXDOUBLE && z < scene->storeys.v[best].elevation)
        best = i;
    }
  out->storey = best;
}
