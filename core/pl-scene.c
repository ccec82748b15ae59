/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-scene"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-scene.h"
#include "pl-catalog.h"
#include "pl-geom.h"
#include "pl-scene-index.h"

G_DEFINE_QUARK (pl-scene-error-quark, pl_scene_error)

PlScene *
pl_scene_new (PlCatalog *catalog)
{
  PlScene *s = g_new0 (PlScene, 1);
  s->catalog = catalog ? pl_catalog_ref (catalog) : pl_catalog_new ();
  s->name = g_strdup ("");
  return s;
}

static void
cell_clear (PlCell *c)
{
  g_free (c->name);
  PL_ARRAY_CLEAR (c->polygon);
  PL_ARRAY_CLEAR (c->portals);
  PL_ARRAY_CLEAR (c->objects);
}

void
pl_scene_free (PlScene *s)
{
  if (s == NULL)
    return;
  for (guint i = 0; i < s->storeys.n; i++)
    g_free (s->storeys.v[i].name);
  for (guint i = 0; i < s->cells.n; i++)
    cell_clear (&s->cells.v[i]);
  for (guint i = 0; i < s->objects.n; i++)
    PL_ARRAY_CLEAR (s->objects.v[i].cells);
  for (guint i = 0; i < s->paths.n; i++)
    pl_path_free (s->paths.v[i]);
  PL_ARRAY_CLEAR (s->storeys);
  PL_ARRAY_CLEAR (s->walls);
  PL_ARRAY_CLEAR (s->openings);
  PL_ARRAY_CLEAR (s->cells);
  PL_ARRAY_CLEAR (s->portals);
  PL_ARRAY_CLEAR (s->objects);
  PL_ARRAY_CLEAR (s->lights);
  PL_ARRAY_CLEAR (s->paths);
  g_clear_pointer (&s->catalog, pl_catalog_unref);
  g_free (s->name);
  g_free (s);
}

#define DUP_ARRAY(dst, src) G_STMT_START { \
    (dst).n = (dst).cap = (src).n; \
    (dst).v = (src).n ? g_memdup2 ((src).v, (gsize) (src).n * sizeof *(src).v) : NULL; \
  } G_STMT_END

PlScene *
pl_scene_copy (const PlScene *src)
{
  PlScene *s = g_new0 (PlScene, 1);
  s->name = g_strdup (src->name);
  s->catalog = pl_catalog_ref (src->catalog);
  s->revision = src->revision;
  DUP_ARRAY (s->storeys, src->storeys);
  for (guint i = 0; i < s->storeys.n; i++)
    s->storeys.v[i].name = g_strdup (src->storeys.v[i].name);
  DUP_ARRAY (s->walls, src->walls);
  DUP_ARRAY (s->openings, src->openings);
  DUP_ARRAY (s->portals, src->portals);
  DUP_ARRAY (s->lights, src->lights);
  DUP_ARRAY (s->cells, src->cells);
  for (guint i = 0; i < s->cells.n; i++)
    {
      PlCell *c = &s->cells.v[i];
      const PlCell *o = &src->cells.v[i];
      c->name = g_strdup (o->name);
      DUP_ARRAY (c->polygon, o->polygon);
      DUP_ARRAY (c->portals, o->portals);
      DUP_ARRAY (c->objects, o->objects);
    }
  DUP_ARRAY (s->objects, src->objects);
  for (guint i = 0; i < s->objects.n; i++)
    DUP_ARRAY (s->objects.v[i].cells, src->objects.v[i].cells);
  for (guint i = 0; i < src->paths.n; i++)
    PL_ARRAY_APPEND (s->paths, pl_path_copy (src->paths.v[i]));
  return s;
}

guint
pl_scene_add_storey (PlScene *s, const char *name, double elevation, double height)
{
  PlStorey *st = PL_ARRAY_PUSH (s->storeys);
  st->name = g_strdup (name ? name : "");
  st->elevation = elevation;
  st->height = height;
  s->revision++;
  return s->storeys.n - 1;
}

guint
pl_scene_add_wall (PlScene *s, guint storey, PlVec2 a, PlVec2 b, double thickness, double height)
{
  PlWall *w = PL_ARRAY_PUSH (s->walls);
  w->storey = storey;
  w->a = a;
  w->b = b;
  w->thickness = thickness;
  w->height = height;
  s->revision++;
  return s->walls.n - 1;
}

guint
pl_scene_add_opening (PlScene *s, const PlOpening *opening)
{
  PL_ARRAY_APPEND (s->openings, *opening);
  s->revision++;
  return s->openings.n - 1;
}

guint
pl_scene_add_cell (PlScene *s, const char *name, PlCellKind kind, guint storey,
                   const PlVec2 *polygon, guint n)
{
  PlCell *c = PL_ARRAY_PUSH (s->cells);
  c->name = g_strdup (name ? name : "");
  c->kind = kind;
  c->storey = storey;
  for (guint i = 0; i < n; i++)
    PL_ARRAY_APPEND (c->polygon, polygon[i]);
  c->has_floor = c->has_ceiling = TRUE;
  s->revision++;
  return s->cells.n - 1;
}

guint
pl_scene_add_portal (PlScene *s, PlPortalKind kind, guint cell0, guint cell1,
                     PlVec2 a, PlVec2 b, gint opening)
{
  PlPortal *p = PL_ARRAY_PUSH (s->portals);
  p->kind = kind;
  p->cell[0] = cell0;
  p->cell[1] = cell1;
  p->a = a;
  p->b = b;
  p->opening = opening;
  s->revision++;
  return s->portals.n - 1;
}

guint
pl_scene_add_object (PlScene *s, guint type, guint storey, PlVec3 position, double yaw, PlVec3 scale)
{
  PlObject *o = PL_ARRAY_PUSH (s->objects);
  o->type = type;
  o->storey = storey;
  o->position = position;
  o->yaw = yaw;
  o->scale = scale;
  s->revision++;
  return s->objects.n - 1;
}

guint
pl_scene_add_light (PlScene *s, guint storey, PlVec3 position, double intensity)
{
  PlLight *l = PL_ARRAY_PUSH (s->lights);
  l->storey = storey;
  l->position = position;
  l->intensity = intensity;
  l->color[0] = l->color[1] = l->color[2] = 1.0;
  s->revision++;
  return s->lights.n - 1;
}

guint
pl_scene_add_path (PlScene *s, PlPath *path)
{
  PL_ARRAY_APPEND (s->paths, path);
  s->revision++;
  return s->paths.n - 1;
}

/* Bounds and footprint of one object from its type and transform. */
static void
object_compute_bounds (const PlScene *s, PlObject *o)
{
  const PlFurnitureType *t = pl_catalog_get (s->catalog, o->type);
  double c = cos (o->yaw), sn = sin (o->yaw);
  double hx = t->half_extent.x * o->scale.x, hy = t->half_extent.y * o->scale.y;
  const double corners[4][2] = { { -hx, -hy }, { hx, -hy }, { hx, hy }, { -hx, hy } };
  PlBox2 b2 = pl_box2_empty ();

  /* A negative scale mirrors the footprint: keep its winding counter-clockwise. */
  gboolean mirrored = (o->scale.x < 0) != (o->scale.y < 0);
  for (guint k = 0; k < 4; k++)
    {
      guint j = mirrored ? 3 - k : k;
      PlVec2 p = pl_vec2 (o->position.x + corners[j][0] * c - corners[j][1] * sn,
                          o->position.y + corners[j][0] * sn + corners[j][1] * c);
      o->footprint[k] = p;
      pl_box2_add (&b2, p);
    }
  o->box.min = pl_vec3 (b2.min.x, b2.min.y, o->position.z);
  o->box.max = pl_vec3 (b2.max.x, b2.max.y, o->position.z + t->height * fabs (o->scale.z));
  o->center = pl_vec2 (o->position.x, o->position.y);
  o->radius = hypot (hx, hy);
}

static void
cell_remove_object (PlCell *c, guint object)
{
  for (guint k = 0; k < c->objects.n; k++)
    if (c->objects.v[k] == object)
      {
        memmove (&c->objects.v[k], &c->objects.v[k + 1], (c->objects.n - k - 1) * sizeof (guint));
        c->objects.n--;
        return;
      }
}

/* Inserts keeping the list sorted, so membership order never depends on edit history. */
static void
cell_insert_object (PlCell *c, guint object)
{
  guint k = 0;
  while (k < c->objects.n && c->objects.v[k] < object)
    k++;
  if (k < c->objects.n && c->objects.v[k] == object)
    return;
  PL_ARRAY_PUSH (c->objects);
  memmove (&c->objects.v[k + 1], &c->objects.v[k], (c->objects.n - k - 1) * sizeof (guint));
  c->objects.v[k] = object;
}

static void
object_compute_membership (PlScene *s, guint index)
{
  PlObject *o = &s->objects.v[index];
  PlBox2 fb = { { o->box.min.x, o->box.min.y }, { o->box.max.x, o->box.max.y } };
  o->cells.n = 0;
  for (guint i = 0; i < s->cells.n; i++)
    {
      PlCell *c = &s->cells.v[i];
      if (c->storey != o->storey || !pl_box2_overlaps (&c->bounds, &fb))
        continue;
      if (pl_convex_overlap (c->polygon.v, c->polygon.n, o->footprint, 4))
        PL_ARRAY_APPEND (o->cells, i);
    }
}

static void
cell_compute_bounds (PlCell *c)
{
  c->bounds = pl_box2_empty ();
  for (guint k = 0; k < c->polygon.n; k++)
    pl_box2_add (&c->bounds, c->polygon.v[k]);
}

/* Bounds and membership of every object, finding candidate cells through a
 * uniform grid (linear in the scene's size). Cell lists come out ascending
 * because objects are visited in order; each list is allocated once. */
static void
finish_objects (PlScene *s)
{
  g_autoptr (PlCellIndex) idx = pl_cell_index_new (s);
  guint n_types = pl_catalog_n_types (s->catalog);
  guint *counts = g_new0 (guint, MAX (s->cells.n, 1u));
  for (guint i = 0; i < s->objects.n; i++)
    {
      PlObject *o = &s->objects.v[i];
      o->cells.n = 0;
      if (o->type >= n_types)
        continue;
      object_compute_bounds (s, o);
      PlBox2 fb = { { o->box.min.x, o->box.min.y }, { o->box.max.x, o->box.max.y } };
      const guint *cand;
      guint nc = pl_cell_index_query (idx, o->storey, &fb, &cand);
      for (guint k = 0; k < nc; k++)
        {
          const PlCell *c = &s->cells.v[cand[k]];
          if (pl_convex_overlap (c->polygon.v, c->polygon.n, o->footprint, 4))
            {
              PL_ARRAY_APPEND (o->cells, cand[k]);
              counts[cand[k]]++;
            }
        }
    }
  for (guint c = 0; c < s->cells.n; c++)
    {
      PlCell *cell = &s->cells.v[c];
      cell->objects.v = pl_array_reserve (cell->objects.v, &cell->objects.cap, counts[c], sizeof (guint));
    }
  for (guint i = 0; i < s->objects.n; i++)
    {
      const PlObject *o = &s->objects.v[i];
      for (guint k = 0; k < o->cells.n; k++)
        {
          PlCell *cell = &s->cells.v[o->cells.v[k]];
          cell->objects.v[cell->objects.n++] = i;
        }
    }
  g_free (counts);
}

void
pl_scene_finish (PlScene *s)
{
  for (guint i = 0; i < s->cells.n; i++)
    {
      PlCell *c = &s->cells.v[i];
      cell_compute_bounds (c);
      c->portals.n = 0;
      c->objects.n = 0;
      c->has_floor = c->has_ceiling = TRUE;
    }
  for (guint p = 0; p < s->portals.n; p++)
    {
      PlPortal *po = &s->portals.v[p];
      for (guint k = 0; k < 2; k++)
        if (po->cell[k] < s->cells.n && (k == 0 || po->cell[1] != po->cell[0]))
          PL_ARRAY_APPEND (s->cells.v[po->cell[k]].portals, p);
      if (po->kind == PL_PORTAL_STAIR && po->cell[0] < s->cells.n && po->cell[1] < s->cells.n)
        {
          s->cells.v[po->cell[0]].has_ceiling = FALSE;
          s->cells.v[po->cell[1]].has_floor = FALSE;
        }
    }
  finish_objects (s);
}

void
pl_scene_update_object (PlScene *s, guint index)
{
  PlObject *o = &s->objects.v[index];
  for (guint k = 0; k < o->cells.n; k++)
    cell_remove_object (&s->cells.v[o->cells.v[k]], index);
  object_compute_bounds (s, o);
  object_compute_membership (s, index);
  for (guint k = 0; k < o->cells.n; k++)
    cell_insert_object (&s->cells.v[o->cells.v[k]], index);
  s->revision++;
}

void
pl_scene_remove_object (PlScene *s, guint index)
{
  g_return_if_fail (index < s->objects.n);
  PL_ARRAY_CLEAR (s->objects.v[index].cells);
  memmove (&s->objects.v[index], &s->objects.v[index + 1],
           (s->objects.n - index - 1) * sizeof (PlObject));
  s->objects.n--;
  /* Renumber cell lists. */
  for (guint i = 0; i < s->cells.n; i++)
    {
      PlCell *c = &s->cells.v[i];
      guint m = 0;
      for (guint k = 0; k < c->objects.n; k++)
        {
          guint ob = c->objects.v[k];
          if (ob == index)
            continue;
          c->objects.v[m++] = ob > index ? ob - 1 : ob;
        }
      c->objects.n = m;
    }
  s->revision++;
}

gboolean
pl_scene_set_door_open (PlScene *s, guint opening, gboolean open)
{
  g_return_val_if_fail (opening < s->openings.n, FALSE);
  PlOpening *op = &s->openings.v[opening];
  if (op->kind != PL_OPENING_DOOR)
    return FALSE;
  if (op->open != !!open)
    {
      op->open = !!open;
      s->revision++;
    }
  return TRUE;
}

gboolean
pl_scene_portal_passable (const PlScene *s, guint portal)
{
  const PlPortal *p = &s->portals.v[portal];
  if (p->opening < 0)
    return TRUE;
  const PlOpening *op = &s->openings.v[p->opening];
  return op->kind == PL_OPENING_WINDOW || op->open;
}

guint
pl_scene_locate (const PlScene *s, guint storey, PlVec2 q, guint *cells, guint max)
{
  guint n = 0;
  for (guint i = 0; i < s->cells.n && n < max; i++)
    {
      const PlCell *c = &s->cells.v[i];
      if (c->storey != storey || q.x < c->bounds.min.x || q.x > c->bounds.max.x ||
          q.y < c->bounds.min.y || q.y > c->bounds.max.y)
        continue;
      if (pl_convex_contains (c->polygon.v, c->polygon.n, q) >= 0)
        cells[n++] = i;
    }
  return n;
}

void
pl_scene_opening_segment (const PlScene *s, guint opening, PlVec2 *a, PlVec2 *b)
{
  const PlOpening *op = &s->openings.v[opening];
  const PlWall *w = &s->walls.v[op->wall];
  PlVec2 d = pl_vec2_sub (w->b, w->a);
  double len = sqrt (pl_vec2_dot (d, d));
  double t0 = len > 0 ? op->offset / len : 0, t1 = len > 0 ? (op->offset + op->width) / len : 0;
  *a = pl_vec2_lerp (w->a, w->b, t0);
  *b = pl_vec2_lerp (w->a, w->b, t1);
}

static const char *const cell_kind_names[] = { "room", "corridor", "open-area", "stairwell" };
static const char *const portal_kind_names[] = { "open", "door", "window", "stair" };

const char *
pl_cell_kind_to_string (PlCellKind kind)
{
  return kind < G_N_ELEMENTS (cell_kind_names) ? cell_kind_names[kind] : "room";
}

gboolean
pl_cell_kind_from_string (const char *str, PlCellKind *kind)
{
  for (guint i = 0; i < G_N_ELEMENTS (cell_kind_names); i++)
    if (g_strcmp0 (str, cell_kind_names[i]) == 0)
      {
        *kind = (PlCellKind) i;
        return TRUE;
      }
  return FALSE;
}

const char *
pl_portal_kind_to_string (PlPortalKind kind)
{
  return kind < G_N_ELEMENTS (portal_kind_names) ? portal_kind_names[kind] : "open";
}

gboolean
pl_portal_kind_from_string (const char *str, PlPortalKind *kind)
{
  for (guint i = 0; i < G_N_ELEMENTS (portal_kind_names); i++)
    if (g_strcmp0 (str, portal_kind_names[i]) == 0)
      {
        *kind = (PlPortalKind) i;
        return TRUE;
      }
  return FALSE;
}
