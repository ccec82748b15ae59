/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-scene-validate.c: the rules of docs/scene-format.md ("Validation rules").
 *
 * Every message starts with the JSON path of the offending field, in the
 * spelling of the scene file ("openings[2].width: ..."), so the loader can
 * turn it into a file position. Entities are checked in file order (storeys,
 * walls, openings, cells, portals, objects, lights, paths) and the first
 * broken rule is reported. */
#define G_LOG_DOMAIN "pl-scene"
#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>

#include "pl-scene.h"
#include "pl-catalog.h"
#include "pl-geom.h"

/* Objects may reach this far below their storey's floor (rounding in placement). */
#define FLOOR_SLACK 1.0e-6

static gboolean G_GNUC_PRINTF (3, 4)
fail (GError **error, PlSceneError code, const char *format, ...)
{
  va_list args;
  va_start (args, format);
  char *msg = g_strdup_vprintf (format, args);
  va_end (args);
  g_set_error_literal (error, PL_SCENE_ERROR, code, msg);
  g_free (msg);
  return FALSE;
}

/* Coordinates: finite and within PL_SCENE_MAX_COORD. `what` is the path. */
static gboolean
check_coord (GError **error, const char *what, double v)
{
  if (!isfinite (v) || fabs (v) > PL_SCENE_MAX_COORD)
    return fail (error, PL_SCENE_ERROR_FIELD, "%s: coordinate %.15g is not finite or beyond %.15g m from the origin",
                 what, v, PL_SCENE_MAX_COORD);
  return TRUE;
}

/* Sizes: finite, > 0 (or >= 0 when zero_ok) and at most PL_SCENE_MAX_SIZE. */
static gboolean
check_size (GError **error, const char *what, const char *noun, double v, gboolean zero_ok)
{
  if (!isfinite (v) || v > PL_SCENE_MAX_SIZE)
    return fail (error, PL_SCENE_ERROR_FIELD, "%s: %s %.15g is not finite or larger than %.15g m",
                 what, noun, v, PL_SCENE_MAX_SIZE);
  if (zero_ok ? v < 0 : v <= 0)
    return fail (error, PL_SCENE_ERROR_FIELD, "%s: %s must be %s (found %.15g)",
                 what, noun, zero_ok ? "zero or positive" : "positive", v);
  return TRUE;
}

#define PATHF(buf, ...) (g_snprintf (buf, sizeof buf, __VA_ARGS__), buf)

static gboolean
check_vec2 (GError **error, const char *base, PlVec2 v)
{
  char p[96];
  return check_coord (error, PATHF (p, "%s[0]", base), v.x) &&
         check_coord (error, PATHF (p, "%s[1]", base), v.y);
}

static gboolean
check_vec3 (GError **error, const char *base, PlVec3 v)
{
  char p[96];
  return check_coord (error, PATHF (p, "%s[0]", base), v.x) &&
         check_coord (error, PATHF (p, "%s[1]", base), v.y) &&
         check_coord (error, PATHF (p, "%s[2]", base), v.z);
}

static gboolean
check_name (GError **error, const char *what, const char *name)
{
  if (name != NULL && !g_utf8_validate (name, -1, NULL))
    return fail (error, PL_SCENE_ERROR_FIELD, "%s: name is not valid UTF-8", what);
  return TRUE;
}

static gboolean
check_storey_ref (const PlScene *s, GError **error, const char *what, guint storey)
{
  if (storey >= s->storeys.n)
    return fail (error, PL_SCENE_ERROR_REFERENCE, "%s: storey %u does not exist (the scene has %u)",
                 what, storey, s->storeys.n);
  return TRUE;
}

static gboolean
validate_storeys (const PlScene *s, GError **error)
{
  char p[96];
  for (guint i = 0; i < s->storeys.n; i++)
    {
      const PlStorey *st = &s->storeys.v[i];
      if (!check_name (error, PATHF (p, "storeys[%u].name", i), st->name) ||
          !check_coord (error, PATHF (p, "storeys[%u].elevation", i), st->elevation) ||
          !check_size (error, PATHF (p, "storeys[%u].height", i), "storey height", st->height, FALSE))
        return FALSE;
      if (i == 0)
        continue;
      const PlStorey *below = &s->storeys.v[i - 1];
      if (st->elevation <= below->elevation)
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "storeys[%u].elevation: storey elevations must increase (%.15g is not above %.15g)",
                     i, st->elevation, below->elevation);
      if (st->elevation < below->elevation + below->height)
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "storeys[%u].elevation: storey overlaps the one below (floor %.15g is below its ceiling %.15g)",
                     i, st->elevation, below->elevation + below->height);
    }
  return TRUE;
}

static gboolean
validate_walls (const PlScene *s, GError **error)
{
  char p[96];
  for (guint i = 0; i < s->walls.n; i++)
    {
      const PlWall *w = &s->walls.v[i];
      if (!check_storey_ref (s, error, PATHF (p, "walls[%u].storey", i), w->storey) ||
          !check_vec2 (error, PATHF (p, "walls[%u].a", i), w->a) ||
          !check_vec2 (error, PATHF (p, "walls[%u].b", i), w->b) ||
          !check_size (error, PATHF (p, "walls[%u].thickness", i), "wall thickness", w->thickness, FALSE) ||
          !check_size (error, PATHF (p, "walls[%u].height", i), "wall height", w->height, FALSE))
        return FALSE;
      double len = hypot (w->b.x - w->a.x, w->b.y - w->a.y);
      if (w->a.x == w->b.x && w->a.y == w->b.y)
        return fail (error, PL_SCENE_ERROR_GEOMETRY, "walls[%u].b: wall has zero length (b equals a)", i);
      if (len > PL_SCENE_MAX_SIZE)
        return fail (error, PL_SCENE_ERROR_FIELD, "walls[%u].b: wall length %.15g is larger than %.15g m",
                     i, len, PL_SCENE_MAX_SIZE);
      double storey_height = s->storeys.v[w->storey].height;
      if (w->height > storey_height)
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "walls[%u].height: wall is higher than its storey (%.15g > storey height %.15g)",
                     i, w->height, storey_height);
    }
  return TRUE;
}

static gboolean
validate_openings (const PlScene *s, double tol, GError **error)
{
  char p[96];
  for (guint i = 0; i < s->openings.n; i++)
    {
      const PlOpening *op = &s->openings.v[i];
      if (op->kind != PL_OPENING_DOOR && op->kind != PL_OPENING_WINDOW)
        return fail (error, PL_SCENE_ERROR_FIELD, "openings[%u].kind: unknown opening kind %d", i, (int) op->kind);
      if (op->wall >= s->walls.n)
        return fail (error, PL_SCENE_ERROR_REFERENCE, "openings[%u].wall: wall %u does not exist (the scene has %u)",
                     i, op->wall, s->walls.n);
      if (!check_size (error, PATHF (p, "openings[%u].offset", i), "opening offset", op->offset, TRUE) ||
          !check_size (error, PATHF (p, "openings[%u].width", i), "opening width", op->width, FALSE) ||
          !check_size (error, PATHF (p, "openings[%u].sill", i), "sill height", op->sill, TRUE) ||
          !check_size (error, PATHF (p, "openings[%u].head", i), "head height", op->head, FALSE))
        return FALSE;
      const PlWall *w = &s->walls.v[op->wall];
      double len = hypot (w->b.x - w->a.x, w->b.y - w->a.y);
      if (op->offset + op->width > len + tol)
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "openings[%u].width: opening is wider than its wall (offset %.15g + width %.15g > wall length %.15g)",
                     i, op->offset, op->width, len);
      if (op->sill >= op->head)
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "openings[%u].head: head must be above the sill (head %.15g <= sill %.15g)", i, op->head, op->sill);
      if (op->head > w->height)
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "openings[%u].head: opening is above the ceiling (head %.15g > wall height %.15g)",
                     i, op->head, w->height);
      if (op->kind == PL_OPENING_DOOR && op->sill != 0)
        return fail (error, PL_SCENE_ERROR_GEOMETRY, "openings[%u].sill: a door's sill must be 0 (found %.15g)",
                     i, op->sill);
      if (op->hinge != PL_HINGE_START && op->hinge != PL_HINGE_END)
        return fail (error, PL_SCENE_ERROR_FIELD, "openings[%u].hinge: unknown hinge %d", i, (int) op->hinge);
      if (op->swing != 1 && op->swing != -1)
        return fail (error, PL_SCENE_ERROR_FIELD, "openings[%u].swing: swing must be 1 or -1 (found %d)",
                     i, op->swing);
    }
  return TRUE;
}

/* Distinguishes the three ways a polygon can fail to be convex and CCW. */
static gboolean
validate_polygon (const PlCell *c, guint i, GError **error)
{
  char p[96];
  guint n = c->polygon.n;
  if (n < 3)
    return fail (error, PL_SCENE_ERROR_GEOMETRY, "cells[%u].polygon: cell has %u vertices (at least 3 are needed)",
                 i, n);
  for (guint k = 0; k < n; k++)
    if (!check_vec2 (error, PATHF (p, "cells[%u].polygon[%u]", i, k), c->polygon.v[k]))
      return FALSE;
  if (pl_polygon_is_convex_ccw (c->polygon.v, n))
    return TRUE;
  for (guint k = 0; k < n; k++)
    if (pl_orient2d (c->polygon.v[(k + n - 1) % n], c->polygon.v[k], c->polygon.v[(k + 1) % n]) == 0)
      return fail (error, PL_SCENE_ERROR_GEOMETRY,
                   "cells[%u].polygon[%u]: vertex is repeated or collinear with its neighbours", i, k);
  PlVec2 *rev = g_new (PlVec2, n);
  for (guint k = 0; k < n; k++)
    rev[k] = c->polygon.v[n - 1 - k];
  gboolean clockwise = pl_polygon_is_convex_ccw (rev, n);
  g_free (rev);
  if (clockwise)
    return fail (error, PL_SCENE_ERROR_GEOMETRY, "cells[%u].polygon: cell is not counter-clockwise", i);
  return fail (error, PL_SCENE_ERROR_GEOMETRY, "cells[%u].polygon: cell is not convex", i);
}

typedef struct {
  guint  cell, storey;
  PlBox2 box;
} CellSpan;

static int
span_compare (const void *pa, const void *pb)
{
  const CellSpan *a = pa, *b = pb;
  if (a->storey != b->storey)
    return a->storey < b->storey ? -1 : 1;
  if (a->box.min.x != b->box.min.x)
    return a->box.min.x < b->box.min.x ? -1 : 1;
  return a->cell < b->cell ? -1 : a->cell > b->cell;
}

/* Sort and sweep along x per storey: a cell is tested only against the cells
 * whose x range is still open, and exactly only when the y ranges overlap
 * too, so a plan of rooms stays near-linear. Bounds that merely touch cannot
 * hide an interior overlap and are skipped. The reported pair is the one with
 * the smallest later index (then earlier index), independent of sort order. */
static gboolean
validate_overlaps (const PlScene *s, GError **error)
{
  guint n = s->cells.n;
  if (n < 2)
    return TRUE;
  CellSpan *spans = g_new (CellSpan, n);
  guint *active = g_new (guint, n);
  guint n_active = 0, bad_hi = G_MAXUINT, bad_lo = G_MAXUINT;
  for (guint i = 0; i < n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      spans[i].cell = i;
      spans[i].storey = c->storey;
      spans[i].box = pl_box2_empty ();
      for (guint k = 0; k < c->polygon.n; k++)
        pl_box2_add (&spans[i].box, c->polygon.v[k]);
    }
  qsort (spans, n, sizeof *spans, span_compare);
  for (guint i = 0; i < n; i++)
    {
      const CellSpan *cur = &spans[i];
      guint m = 0;
      for (guint k = 0; k < n_active; k++)
        {
          const CellSpan *o = &spans[active[k]];
          if (o->storey != cur->storey || o->box.max.x <= cur->box.min.x)
            continue;   /* closed for good: drop it */
          active[m++] = active[k];
          if (o->box.max.y <= cur->box.min.y || cur->box.max.y <= o->box.min.y)
            continue;
          const PlCell *a = &s->cells.v[o->cell], *b = &s->cells.v[cur->cell];
          if (!pl_convex_overlap (a->polygon.v, a->polygon.n, b->polygon.v, b->polygon.n))
            continue;
          guint hi = MAX (o->cell, cur->cell), lo = MIN (o->cell, cur->cell);
          if (hi < bad_hi || (hi == bad_hi && lo < bad_lo))
            bad_hi = hi, bad_lo = lo;
        }
      n_active = m;
      active[n_active++] = i;
    }
  g_free (spans);
  g_free (active);
  if (bad_hi != G_MAXUINT)
    return fail (error, PL_SCENE_ERROR_GEOMETRY, "cells[%u].polygon: cell overlaps cells[%u]", bad_hi, bad_lo);
  return TRUE;
}

static gboolean
validate_cells (const PlScene *s, GError **error)
{
  char p[96];
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      if (!check_name (error, PATHF (p, "cells[%u].name", i), c->name))
        return FALSE;
      if (c->kind > PL_CELL_STAIRWELL)
        return fail (error, PL_SCENE_ERROR_FIELD, "cells[%u].kind: unknown cell kind %d", i, (int) c->kind);
      if (!check_storey_ref (s, error, PATHF (p, "cells[%u].storey", i), c->storey) ||
          !validate_polygon (c, i, error))
        return FALSE;
    }
  return validate_overlaps (s, error);
}

/* Index of an edge of c containing both a and b within `tol` metres, or -1.
 * Exact when tol is 0; the tolerance lets a door on an oblique wall, whose
 * end points were computed along the wall and rounded, lie on the edge. */
static int
edge_containing (const PlCell *c, PlVec2 a, PlVec2 b, double tol)
{
  guint n = c->polygon.n;
  for (guint k = 0; k < n; k++)
    {
      PlVec2 e0 = c->polygon.v[k], e1 = c->polygon.v[(k + 1) % n];
      if ((pl_point_on_segment (e0, e1, a) || pl_point_segment_dist2 (e0, e1, a) <= tol * tol) &&
          (pl_point_on_segment (e0, e1, b) || pl_point_segment_dist2 (e0, e1, b) <= tol * tol))
        return (int) k;
    }
  return -1;
}

static gboolean
point_on_boundary (const PlCell *c, PlVec2 q)
{
  return pl_convex_contains (c->polygon.v, c->polygon.n, q) == 0;
}

static gboolean
near (PlVec2 p, PlVec2 q, double tol)
{
  return fabs (p.x - q.x) <= tol && fabs (p.y - q.y) <= tol;
}

static gboolean
validate_portal_opening (const PlScene *s, guint i, double tol, const gint *opening_owner, GError **error)
{
  const PlPortal *po = &s->portals.v[i];
  if (po->kind == PL_PORTAL_OPEN || po->kind == PL_PORTAL_STAIR)
    {
      if (po->opening >= 0)
        return fail (error, PL_SCENE_ERROR_REFERENCE, "portals[%u].opening: a%s %s portal has no opening (found %d)",
                     i, po->kind == PL_PORTAL_OPEN ? "n" : "", pl_portal_kind_to_string (po->kind), po->opening);
      return TRUE;
    }
  const char *kind = po->kind == PL_PORTAL_DOOR ? "door" : "window";
  if (po->opening < 0)
    return fail (error, PL_SCENE_ERROR_REFERENCE, "portals[%u].opening: a %s portal needs a %s opening", i, kind, kind);
  const PlOpening *op = &s->openings.v[po->opening];
  if ((po->kind == PL_PORTAL_DOOR) != (op->kind == PL_OPENING_DOOR))
    return fail (error, PL_SCENE_ERROR_REFERENCE, "portals[%u].opening: a %s portal needs a %s opening, openings[%d] is a %s",
                 i, kind, kind, po->opening, op->kind == PL_OPENING_DOOR ? "door" : "window");
  if (opening_owner[po->opening] != (gint) i)
    return fail (error, PL_SCENE_ERROR_REFERENCE, "portals[%u].opening: openings[%d] already belongs to portals[%d]",
                 i, po->opening, opening_owner[po->opening]);
  if (s->walls.v[op->wall].storey != s->cells.v[po->cell[0]].storey)
    return fail (error, PL_SCENE_ERROR_GEOMETRY, "portals[%u].opening: openings[%d] is on another storey than the portal",
                 i, po->opening);
  PlVec2 oa, ob;
  pl_scene_opening_segment (s, (guint) po->opening, &oa, &ob);
  if (!(near (po->a, oa, tol) && near (po->b, ob, tol)) && !(near (po->a, ob, tol) && near (po->b, oa, tol)))
    return fail (error, PL_SCENE_ERROR_GEOMETRY,
                 "portals[%u].opening: portal does not match the segment of openings[%d] "
                 "((%.15g, %.15g)-(%.15g, %.15g), tolerance %.15g m)", i, po->opening, oa.x, oa.y, ob.x, ob.y, tol);
  return TRUE;
}

static gboolean
validate_portal (const PlScene *s, guint i, double tol, const gint *opening_owner, GError **error)
{
  char p[96];
  const PlPortal *po = &s->portals.v[i];
  if (po->kind > PL_PORTAL_STAIR)
    return fail (error, PL_SCENE_ERROR_FIELD, "portals[%u].kind: unknown portal kind %d", i, (int) po->kind);
  for (guint k = 0; k < 2; k++)
    if (po->cell[k] >= s->cells.n)
      return fail (error, PL_SCENE_ERROR_REFERENCE, "portals[%u].cells[%u]: cell %u does not exist (the scene has %u)",
                   i, k, po->cell[k], s->cells.n);
  if (po->cell[0] == po->cell[1])
    return fail (error, PL_SCENE_ERROR_REFERENCE, "portals[%u].cells: a portal must join two different cells (both are %u)",
                 i, po->cell[0]);
  if (po->opening >= 0 && (guint) po->opening >= s->openings.n)
    return fail (error, PL_SCENE_ERROR_REFERENCE, "portals[%u].opening: opening %d does not exist (the scene has %u)",
                 i, po->opening, s->openings.n);
  if (!check_vec2 (error, PATHF (p, "portals[%u].a", i), po->a) ||
      !check_vec2 (error, PATHF (p, "portals[%u].b", i), po->b))
    return FALSE;
  const PlCell *c0 = &s->cells.v[po->cell[0]], *c1 = &s->cells.v[po->cell[1]];
  if (po->kind == PL_PORTAL_STAIR)
    {
      if (c1->storey != c0->storey + 1)
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "portals[%u].cells: a stair portal joins a cell to one on the storey above "
                     "(cells[%u] is on storey %u, cells[%u] on storey %u)",
                     i, po->cell[0], c0->storey, po->cell[1], c1->storey);
      if (!pl_convex_overlap (c0->polygon.v, c0->polygon.n, c1->polygon.v, c1->polygon.n))
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "portals[%u].cells: the footprints of cells[%u] and cells[%u] do not overlap",
                     i, po->cell[0], po->cell[1]);
      return validate_portal_opening (s, i, tol, opening_owner, error);
    }
  if (c0->storey != c1->storey)
    return fail (error, PL_SCENE_ERROR_GEOMETRY,
                 "portals[%u].cells: cells[%u] and cells[%u] are on different storeys (only stair portals join storeys)",
                 i, po->cell[0], po->cell[1]);
  if (po->a.x == po->b.x && po->a.y == po->b.y)
    return fail (error, PL_SCENE_ERROR_GEOMETRY, "portals[%u].b: portal has zero length (b equals a)", i);
  for (guint k = 0; k < 2; k++)
    {
      const PlCell *c = k == 0 ? c0 : c1;
      if (edge_containing (c, po->a, po->b, tol) >= 0)
        continue;
      const char *end = !point_on_boundary (c, po->a) ? "a" : "b";
      return fail (error, PL_SCENE_ERROR_GEOMETRY,
                   "portals[%u].%s: portal is not on the shared boundary of its two cells "
                   "(not on an edge of cells[%u])", i, end, po->cell[k]);
    }
  return validate_portal_opening (s, i, tol, opening_owner, error);
}

static gboolean
validate_portals (const PlScene *s, double tol, GError **error)
{
  /* The first portal to name each opening owns it; a second one is an error. */
  gint *owner = g_new (gint, MAX (s->openings.n, 1u));
  for (guint k = 0; k < s->openings.n; k++)
    owner[k] = -1;
  for (guint i = 0; i < s->portals.n; i++)
    {
      gint op = s->portals.v[i].opening;
      if (op >= 0 && (guint) op < s->openings.n && owner[op] < 0)
        owner[op] = (gint) i;
    }
  gboolean ok = TRUE;
  for (guint i = 0; i < s->portals.n && ok; i++)
    ok = validate_portal (s, i, tol, owner, error);
  g_free (owner);
  return ok;
}

static gboolean
validate_objects (const PlScene *s, GError **error)
{
  char p[96];
  guint n_types = pl_catalog_n_types (s->catalog);
  for (guint i = 0; i < s->objects.n; i++)
    {
      const PlObject *o = &s->objects.v[i];
      if (o->type >= n_types)
        return fail (error, PL_SCENE_ERROR_REFERENCE, "objects[%u].type: furniture type %u does not exist (the catalog has %u)",
                     i, o->type, n_types);
      if (!check_storey_ref (s, error, PATHF (p, "objects[%u].storey", i), o->storey) ||
          !check_vec3 (error, PATHF (p, "objects[%u].position", i), o->position) ||
          !check_coord (error, PATHF (p, "objects[%u].yaw", i), o->yaw))
        return FALSE;
      const double sc[3] = { o->scale.x, o->scale.y, o->scale.z };
      for (guint k = 0; k < 3; k++)
        if (!isfinite (sc[k]) || sc[k] <= 0 || sc[k] > PL_SCENE_MAX_SIZE)
          return fail (error, PL_SCENE_ERROR_FIELD, "objects[%u].scale[%u]: scale must be positive and finite (found %.15g)",
                       i, k, sc[k]);
      double floor_z = pl_scene_floor_z (s, o->storey);
      if (o->position.z < floor_z - FLOOR_SLACK)
        return fail (error, PL_SCENE_ERROR_GEOMETRY, "objects[%u].position[2]: object is sunk into the floor (z %.15g < floor %.15g)",
                     i, o->position.z, floor_z);
      if (o->cells.n == 0)
        return fail (error, PL_SCENE_ERROR_GEOMETRY, "objects[%u].position: object is outside every cell of storey %u",
                     i, o->storey);
    }
  return TRUE;
}

static gboolean
validate_lights (const PlScene *s, GError **error)
{
  char p[96];
  for (guint i = 0; i < s->lights.n; i++)
    {
      const PlLight *l = &s->lights.v[i];
      if (!check_storey_ref (s, error, PATHF (p, "lights[%u].storey", i), l->storey) ||
          !check_vec3 (error, PATHF (p, "lights[%u].position", i), l->position))
        return FALSE;
      double lo = pl_scene_floor_z (s, l->storey), hi = pl_scene_ceiling_z (s, l->storey);
      if (l->position.z < lo || l->position.z > hi)
        return fail (error, PL_SCENE_ERROR_GEOMETRY,
                     "lights[%u].position[2]: light is outside its storey's height range (z %.15g not in [%.15g, %.15g])",
                     i, l->position.z, lo, hi);
      for (guint k = 0; k < 3; k++)
        if (!(l->color[k] >= 0 && l->color[k] <= 1))
          return fail (error, PL_SCENE_ERROR_FIELD, "lights[%u].color[%u]: colour components lie in [0, 1] (found %.15g)",
                       i, k, l->color[k]);
      if (!(isfinite (l->intensity) && l->intensity >= 0 && l->intensity <= PL_SCENE_MAX_SIZE))
        return fail (error, PL_SCENE_ERROR_FIELD, "lights[%u].intensity: intensity must be finite and >= 0 (found %.15g)",
                     i, l->intensity);
    }
  return TRUE;
}

gboolean
pl_path_validate (const PlPath *path, GError **error)
{
  char p[96];
  if (!check_name (error, "name", path->name))
    return FALSE;
  if (!(path->fov > 0 && path->fov < G_PI))
    return fail (error, PL_SCENE_ERROR_FIELD, "fov: field of view must lie strictly between 0 and pi radians (found %.15g)",
                 path->fov);
  if (path->frames < 1)
    return fail (error, PL_SCENE_ERROR_FIELD, "frames: a path is rendered in at least 1 frame");
  if (path->keys.n == 0)
    return fail (error, PL_SCENE_ERROR_FIELD, "keys: a path needs at least one key frame");
  for (guint k = 0; k < path->keys.n; k++)
    {
      const PlKeyFrame *key = &path->keys.v[k];
      if (!isfinite (key->t) || fabs (key->t) > PL_SCENE_MAX_COORD)
        return fail (error, PL_SCENE_ERROR_FIELD, "keys[%u].t: time %.15g is not finite", k, key->t);
      if (k > 0 && key->t <= path->keys.v[k - 1].t)
        return fail (error, PL_SCENE_ERROR_FIELD, "keys[%u].t: key times must increase (%.15g is not after %.15g)",
                     k, key->t, path->keys.v[k - 1].t);
      if (!check_vec3 (error, PATHF (p, "keys[%u].eye", k), key->eye) ||
          !check_coord (error, PATHF (p, "keys[%u].yaw", k), key->yaw))
        return FALSE;
      if (!(fabs (key->pitch) <= G_PI / 2))
        return fail (error, PL_SCENE_ERROR_FIELD, "keys[%u].pitch: pitch lies in [-pi/2, pi/2] (found %.15g)",
                     k, key->pitch);
    }
  return TRUE;
}

/* The portal tolerance: relative 1e-9 of the largest coordinate of the plan,
 * at least 1e-9 m. Far above the rounding of pl_scene_opening_segment (a few
 * ulps) and far below anything a modeller means. */
static double
scene_tolerance (const PlScene *s)
{
  double m = 1.0;
  for (guint i = 0; i < s->walls.n; i++)
    {
      const PlWall *w = &s->walls.v[i];
      m = MAX (m, MAX (MAX (fabs (w->a.x), fabs (w->a.y)), MAX (fabs (w->b.x), fabs (w->b.y))));
    }
  for (guint i = 0; i < s->cells.n; i++)
    for (guint k = 0; k < s->cells.v[i].polygon.n; k++)
      {
        PlVec2 v = s->cells.v[i].polygon.v[k];
        m = MAX (m, MAX (fabs (v.x), fabs (v.y)));
      }
  return 1e-9 * (isfinite (m) ? m : 1.0);
}

/* Precondition: pl_scene_finish() has run since the last change (object cell
 * membership decides the "outside every cell" rule). */
gboolean
pl_scene_validate (const PlScene *s, GError **error)
{
  g_return_val_if_fail (s != NULL, FALSE);
  double tol = scene_tolerance (s);
  if (!check_name (error, "name", s->name) ||
      !validate_storeys (s, error) ||
      !validate_walls (s, error) ||
      !validate_openings (s, tol, error) ||
      !validate_cells (s, error) ||
      !validate_portals (s, tol, error) ||
      !validate_objects (s, error) ||
      !validate_lights (s, error))
    return FALSE;
  for (guint i = 0; i < s->paths.n; i++)
    if (!pl_path_validate (s->paths.v[i], error))
      {
        g_prefix_error (error, "paths[%u].", i);
        return FALSE;
      }
  return TRUE;
}
