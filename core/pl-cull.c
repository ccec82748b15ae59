/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-cull"
#include "config.h"

#include <math.h>
#include <string.h>
#include <time.h>

#include "pl-geom.h"
#include "pl-cull-private.h"

static const char *const method_names[PL_CULL_N_METHODS] = {
  "none", "vfc-box", "vfc-circle", "pvs+vfc", "dv-object", "dv-polygon",
};

const char *
pl_cull_method_name (PlCullMethod method)
{
  return method < PL_CULL_N_METHODS ? method_names[method] : NULL;
}

gboolean
pl_cull_method_from_name (const char *name, PlCullMethod *method)
{
  for (guint i = 0; i < PL_CULL_N_METHODS; i++)
    if (g_strcmp0 (name, method_names[i]) == 0)
      {
        if (method)
          *method = (PlCullMethod) i;
        return TRUE;
      }
  return FALSE;
}

/* Visible sets */

void
pl_visible_set_init (PlVisibleSet *set, const PlScene *scene)
{
  memset (set, 0, sizeof *set);
  pl_bitset_init (&set->cells, scene->cells.n);
  pl_bitset_init (&set->objects, scene->objects.n);
  pl_bitset_init (&set->doors, scene->openings.n);
}

void
pl_visible_set_clear (PlVisibleSet *set)
{
  pl_bitset_clear (&set->cells);
  pl_bitset_clear (&set->objects);
  pl_bitset_clear (&set->doors);
  PL_ARRAY_CLEAR (set->polygons);
  memset (&set->stats, 0, sizeof set->stats);
}

/* Empties the set, keeping its memory (no allocation). */
void
pl_visible_set_reset (PlVisibleSet *set)
{
  pl_bitset_reset (&set->cells);
  pl_bitset_reset (&set->objects);
  pl_bitset_reset (&set->doors);
  set->polygons.n = 0;
  set->polygon_level = FALSE;
  memset (&set->stats, 0, sizeof set->stats);
}

/* Resizes the bitsets of a set made for another scene (or never initialised:
 * words NULL) so that any set can be passed to pl_culler_run(). */
static void
visible_set_fit (PlVisibleSet *set, const PlScene *scene)
{
  PlBitset *b[3] = { &set->cells, &set->objects, &set->doors };
  const guint n[3] = { scene->cells.n, scene->objects.n, scene->openings.n };
  for (guint i = 0; i < 3; i++)
    if (b[i]->words == NULL || b[i]->n_bits != n[i])
      {
        pl_bitset_clear (b[i]);
        pl_bitset_init (b[i], n[i]);
      }
}

/* The culler */

PlCuller *
pl_culler_new (const PlScene *scene, const PlModel *model)
{
  g_return_val_if_fail (scene != NULL, NULL);
  PlCuller *c = g_new0 (PlCuller, 1);
  c->scene = scene;
  c->model = model;
  _pl_culler_sync (c);
  return c;
}

static void
derived_clear (PlCuller *c)
{
  g_clear_pointer (&c->cell_portal_start, g_free);
  g_clear_pointer (&c->cell_portals, g_free);
  g_clear_pointer (&c->cell_door_start, g_free);
  g_clear_pointer (&c->cell_doors, g_free);
  g_clear_pointer (&c->door_cells, g_free);
  g_clear_pointer (&c->grid_start, g_free);
  g_clear_pointer (&c->grid_items, g_free);
  g_clear_pointer (&c->walls, g_free);
  g_clear_pointer (&c->wall_grid_start, g_free);
  g_clear_pointer (&c->wall_grid_items, g_free);
  g_clear_pointer (&c->wall_cell_start, g_free);
  g_clear_pointer (&c->wall_cells, g_free);
}

static void
scratch_clear (PlCuller *c)
{
  g_clear_pointer (&c->eye_cells, g_free);
  g_clear_pointer (&c->cell_stamp, g_free);
  g_clear_pointer (&c->cell_head, g_free);
  g_clear_pointer (&c->obj_stamp, g_free);
  g_clear_pointer (&c->obj_state, g_free);
  g_clear_pointer (&c->obj_partial, g_free);
  g_clear_pointer (&c->door_stamp, g_free);
  g_clear_pointer (&c->portal_on_path, g_free);
}

void
pl_culler_free (PlCuller *c)
{
  if (c == NULL)
    return;
  derived_clear (c);
  scratch_clear (c);
  PL_ARRAY_CLEAR (c->visits);
  PL_ARRAY_CLEAR (c->stack);
  PL_ARRAY_CLEAR (c->visited_cells);
  PL_ARRAY_CLEAR (c->accepted_objects);
  PL_ARRAY_CLEAR (c->partial_objects);
  PL_ARRAY_CLEAR (c->partials);
  PL_ARRAY_CLEAR (c->step_whole);
  PL_ARRAY_CLEAR (c->step_partial);
  PL_ARRAY_CLEAR (c->step_rejected);
  PL_ARRAY_CLEAR (c->drawn_doors);
  PL_ARRAY_CLEAR (c->wedge_list);
  PL_ARRAY_CLEAR (c->eye_walls);
  g_free (c);
}

void
pl_culler_set_pvs (PlCuller *c, const PlPvs *pvs)
{
  c->pvs = pvs;
}

/* Per-cell portal records and door adjacency. Doors normally take their cells
 * from the portal their opening makes; a door with no portal (an exterior
 * door) belongs to the cells of its storey that contain its midpoint (found
 * through the locate grid, which must be built first). */
static void
build_topology (PlCuller *c)
{
  const PlScene *s = c->scene;
  guint nc = s->cells.n, no = s->openings.n;

  c->cell_portal_start = g_new0 (guint, nc + 1);
  for (guint i = 0; i < nc; i++)
    c->cell_portal_start[i + 1] = c->cell_portal_start[i] + s->cells.v[i].portals.n;
  c->cell_portals = g_new0 (PlCullPortal, MAX (c->cell_portal_start[nc], 1u));
  for (guint i = 0; i < nc; i++)
    {
      const PlCell *cell = &s->cells.v[i];
      for (guint k = 0; k < cell->portals.n; k++)
        {
          guint p = cell->portals.v[k];
          const PlPortal *po = &s->portals.v[p];
          PlCullPortal *r = &c->cell_portals[c->cell_portal_start[i] + k];
          r->portal = p;
          /* A portal to no valid cell (an unvalidated scene) leads nowhere. */
          r->other = pl_portal_other (po, i) < nc && po->cell[0] < nc ? pl_portal_other (po, i) : G_MAXUINT;
          r->a = po->a;
          r->b = po->b;
          r->stair = po->kind == PL_PORTAL_STAIR;
          r->footprint = po->cell[0];
        }
    }

  c->door_cells = g_new (guint, 2 * MAX (no, 1u));
  for (guint i = 0; i < 2 * no; i++)
    c->door_cells[i] = G_MAXUINT;
  for (guint p = 0; p < s->portals.n; p++)
    {
      const PlPortal *po = &s->portals.v[p];
      if (po->opening >= 0 && (guint) po->opening < no && po->kind != PL_PORTAL_STAIR)
        {
          c->door_cells[2 * po->opening] = po->cell[0];
          c->door_cells[2 * po->opening + 1] = po->cell[1] != po->cell[0] ? po->cell[1] : G_MAXUINT;
        }
    }
  for (guint o = 0; o < no; o++)
    {
      const PlOpening *op = &s->openings.v[o];
      if (op->kind != PL_OPENING_DOOR || c->door_cells[2 * o] != G_MAXUINT || op->wall >= s->walls.n)
        continue;
      PlVec2 a, b;
      pl_scene_opening_segment (s, o, &a, &b);
      guint found[8];
      guint n = _pl_culler_locate_max (c, s->walls.v[op->wall].storey, pl_vec2_lerp (a, b, 0.5), found,
                                       G_N_ELEMENTS (found));
      for (guint k = 0; k < MIN (n, 2u); k++)
        c->door_cells[2 * o + k] = found[k];
    }

  c->cell_door_start = g_new0 (guint, nc + 1);
  for (guint o = 0; o < no; o++)
    if (s->openings.v[o].kind == PL_OPENING_DOOR)
      for (guint k = 0; k < 2; k++)
        if (c->door_cells[2 * o + k] < nc)
          c->cell_door_start[c->door_cells[2 * o + k] + 1]++;
  for (guint i = 0; i < nc; i++)
    c->cell_door_start[i + 1] += c->cell_door_start[i];
  c->cell_doors = g_new (guint, MAX (c->cell_door_start[nc], 1u));
  g_autofree guint *fill = g_memdup2 (c->cell_door_start, (nc + 1) * sizeof (guint));
  for (guint o = 0; o < no; o++)
    if (s->openings.v[o].kind == PL_OPENING_DOOR)
      for (guint k = 0; k < 2; k++)
        if (c->door_cells[2 * o + k] < nc)
          c->cell_doors[fill[c->door_cells[2 * o + k]]++] = o;
}

void
_pl_culler_sync (PlCuller *c)
{
  const PlScene *s = c->scene;
  gboolean resized = !c->derived || c->n_cells != s->cells.n || c->n_objects != s->objects.n ||
                     c->n_openings != s->openings.n || c->n_portals != s->portals.n;
  if (!resized && c->revision == s->revision)
    return;
  derived_clear (c);
  _pl_culler_build_locate (c);
  build_topology (c);
  if (resized)
    {
      scratch_clear (c);
      c->n_cells = s->cells.n;
      c->n_objects = s->objects.n;
      c->n_openings = s->openings.n;
      c->n_portals = s->portals.n;
      c->eye_cells = g_new0 (guint, MAX (c->n_cells, 1u));
      c->cell_stamp = g_new0 (guint, MAX (c->n_cells, 1u));
      c->cell_head = g_new0 (gint, MAX (c->n_cells, 1u));
      c->obj_stamp = g_new0 (guint, MAX (c->n_objects, 1u));
      c->obj_state = g_new0 (guint8, MAX (c->n_objects, 1u));
      c->obj_partial = g_new0 (gint, MAX (c->n_objects, 1u));
      c->door_stamp = g_new0 (guint, MAX (c->n_openings, 1u));
      c->portal_on_path = g_new0 (guint8, MAX (c->n_portals, 1u));
      c->stamp = 0;
    }
  const PlModel *m = c->model;
  c->model_ok = m != NULL && m->n_cells == s->cells.n && m->n_openings == s->openings.n &&
                m->n_objects == s->objects.n;
  c->revision = s->revision;
  c->derived = TRUE;
}

void
_pl_culler_next_stamp (PlCuller *c)
{
  if (++c->stamp == 0)
    {
      memset (c->cell_stamp, 0, MAX (c->n_cells, 1u) * sizeof (guint));
      memset (c->obj_stamp, 0, MAX (c->n_objects, 1u) * sizeof (guint));
      memset (c->door_stamp, 0, MAX (c->n_openings, 1u) * sizeof (guint));
      c->stamp = 1;
    }
}

guint
_pl_culler_cell_tris (const PlCuller *c, guint cell)
{
  return c->model_ok ? c->model->cell_tris[cell].count : 0;
}

guint
_pl_culler_object_tris (const PlCuller *c, guint object)
{
  return c->model_ok ? c->model->object_tris[object].count : 0;
}

guint
_pl_culler_door_tris (const PlCuller *c, guint opening)
{
  return c->model_ok ? c->model->door_tris[opening].count : 0;
}

static inline guint64
monotonic_ns (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (guint64) ts.tv_sec * G_GUINT64_CONSTANT (1000000000) + (guint64) ts.tv_nsec;
}

/* Dispatch. `out->method` tells what was actually applied: pvs+vfc without a
 * PVS, and the cell-based methods when the eye is in no cell, fall back to
 * vfc-box and say so there. A view with a non-finite eye is in no cell; its
 * wedge is the whole plane. */
gboolean
pl_culler_run (PlCuller *c, PlCullMethod method, const PlView *view, PlVisibleSet *out,
               PlDvTrace *trace)
{
  g_return_val_if_fail (c != NULL && view != NULL && out != NULL, FALSE);
  g_return_val_if_fail (method < PL_CULL_N_METHODS, FALSE);
  guint64 t0 = monotonic_ns ();

  _pl_culler_sync (c);
  visible_set_fit (out, c->scene);
  pl_visible_set_reset (out);
  out->method = method;
  if (trace)
    pl_dv_trace_reset (trace);

  PlWedge wedge;
  pl_wedge_from_view (view, &wedge);
  gboolean ok = TRUE;
  guint n = 0;
  switch (method)
    {
    case PL_CULL_NONE:
    case PL_CULL_VFC_BOX:
    case PL_CULL_VFC_CIRCLE:
      _pl_vfc_run (c, method, &wedge, out);
      break;
    case PL_CULL_PVS_VFC:
    case PL_CULL_DV_OBJECT:
    case PL_CULL_DV_POLYGON:
      n = _pl_culler_eye_cells (c, view, method == PL_CULL_PVS_VFC, c->eye_cells);
      if (n == 0)
        ok = FALSE;
      if (method != PL_CULL_PVS_VFC && trace)
        _pl_dv_trace_begin (trace, method, &wedge);
      if (n == 0 || (method == PL_CULL_PVS_VFC && c->pvs == NULL))
        {
          out->method = PL_CULL_VFC_BOX;
          _pl_vfc_run (c, PL_CULL_VFC_BOX, &wedge, out);
        }
      else if (method == PL_CULL_PVS_VFC)
        _pl_vfc_run_pvs (c, &wedge, c->eye_cells, n, out);
      else
        _pl_dv_run (c, method == PL_CULL_DV_POLYGON && c->model_ok, view, &wedge,
                    c->eye_cells, n, out, trace);
      break;
    case PL_CULL_N_METHODS:
    default:
      g_assert_not_reached ();
    }
  out->stats.ns = monotonic_ns () - t0;
  return ok;
}
