/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-dv"
#include "config.h"

#include <math.h>

#include "pl-geom.h"
#include "pl-cull-private.h"

/* Dynamic visibility (paper §4.4): a depth-first walk over portal sequences
 * with an explicit stack (long cycles of cells must not exhaust the C stack),
 * narrowing the wedge at every portal. See pl-dv.h for the rules. */

typedef struct {
  PlCuller     *c;
  gboolean      poly;
  PlVisibleSet *out;
  PlDvTrace    *trace;
  guint         storey;     /* the eye's */
} DvRun;

/* Resets the per-frame marks of object o on first touch in this frame. */
static inline void
object_touch (PlCuller *c, guint o)
{
  if (c->obj_stamp[o] != c->stamp)
    {
      c->obj_stamp[o] = c->stamp;
      c->obj_state[o] = PL_OBJ_NONE;
      c->obj_partial[o] = -1;
    }
}

/* Tests the objects of visit v's cell against its wedge. An object accepted
 * whole earlier is skipped; one only straddling earlier wedges is tested
 * again, since this wedge may contain it or add to what its triangles are
 * tested against. The circle test is a cheap conservative reject in front of
 * the footprint test. */
static void
visit_objects (DvRun *r, guint v)
{
  PlCuller *c = r->c;
  const PlScene *s = c->scene;
  const PlCell *cell = &s->cells.v[c->visits.v[v].cell];
  const PlWedge *w = &c->visits.v[v].wedge;
  c->step_whole.n = c->step_partial.n = c->step_rejected.n = 0;
  for (guint k = 0; k < cell->objects.n; k++)
    {
      guint o = cell->objects.v[k];
      if (o >= s->objects.n)
        continue;
      object_touch (c, o);
      if (c->obj_state[o] == PL_OBJ_WHOLE)
        continue;
      const PlObject *ob = &s->objects.v[o];
      r->out->stats.objects_tested++;
      if (!pl_wedge_meets_circle (w, ob->center, ob->radius) ||
          !pl_wedge_meets_polygon (w, ob->footprint, 4))
        {
          if (r->trace)
            PL_ARRAY_APPEND (c->step_rejected, o);
          continue;
        }
      if (!r->poly || pl_wedge_contains_polygon (w, ob->footprint, 4))
        {
          /* A PARTIAL entry left in partial_objects is skipped later. */
          c->obj_state[o] = PL_OBJ_WHOLE;
          PL_ARRAY_APPEND (c->accepted_objects, o);
          if (r->trace)
            PL_ARRAY_APPEND (c->step_whole, o);
          continue;
        }
      if (c->obj_state[o] == PL_OBJ_NONE)
        PL_ARRAY_APPEND (c->partial_objects, o);
      c->obj_state[o] = PL_OBJ_PARTIAL;
      PlDvPartial *pr = PL_ARRAY_PUSH (c->partials);
      pr->visit = v;
      pr->next = c->obj_partial[o];
      c->obj_partial[o] = (gint) (c->partials.n - 1);
      if (r->trace)
        PL_ARRAY_APPEND (c->step_partial, o);
    }
}

/* Enters `cell` with wedge w: skipped when an earlier visit of the cell (this
 * frame) has a wedge containing w, otherwise registered, its objects tested,
 * and a frame pushed so that its portals get examined. On a storey other
 * than the eye's, the walls there that hold the eye's plan position are
 * crossed at once into every other cell they meet, with the same wedge. */
static void
enter_cell (DvRun *r, guint cell, const PlWedge *w, gint parent_step, guint depth, gint portal,
            gboolean through_wall)
{
  PlCuller *c = r->c;
  gint covered = -1;
  gboolean seen = c->cell_stamp[cell] == c->stamp;
  if (seen)
    for (gint v = c->cell_head[cell]; v >= 0; v = c->visits.v[v].next)
      if (pl_wedge_contains_wedge (&c->visits.v[v].wedge, w))
        {
          covered = v;
          break;
        }
  if (covered >= 0)
    {
      if (r->trace)
        _pl_dv_trace_add_step (r->trace, parent_step, depth, cell, portal, through_wall, w,
                               c->visits.v[covered].step);
      return;
    }
  if (!seen)
    {
      c->cell_stamp[cell] = c->stamp;
      c->cell_head[cell] = -1;
      PL_ARRAY_APPEND (c->visited_cells, cell);
      pl_bitset_set (&r->out->cells, cell);
    }
  guint v = c->visits.n;
  PlDvVisit *vis = PL_ARRAY_PUSH (c->visits);
  vis->cell = cell;
  vis->wedge = *w;
  vis->next = c->cell_head[cell];
  vis->step = r->trace ? (gint) _pl_dv_trace_add_step (r->trace, parent_step, depth, cell, portal,
                                                       through_wall, w, -1) : -1;
  c->cell_head[cell] = (gint) v;
  r->out->stats.cells_visited++;

  visit_objects (r, v);
  if (r->trace)
    _pl_dv_trace_set_objects (r->trace, (guint) vis->step, c->step_whole.v, c->step_whole.n,
                              c->step_partial.v, c->step_partial.n,
                              c->step_rejected.v, c->step_rejected.n);

  if (portal >= 0)
    c->portal_on_path[portal] = 1;
  PlDvFrame *f = PL_ARRAY_PUSH (c->stack);
  f->visit = v;
  f->k = 0;
  f->portal_in = portal;
  f->depth = depth;

  const PlScene *s = c->scene;
  guint storey = s->cells.v[cell].storey;
  if (storey == r->storey || c->eye_walls.n == 0)
    return;
  gint step = c->visits.v[v].step;
  PlWedge wc = c->visits.v[v].wedge;   /* entering may move the visits */
  for (guint k = 0; k < c->eye_walls.n; k++)
    {
      guint wi = c->eye_walls.v[k];
      if (c->walls[wi].storey != storey || !_pl_culler_wall_meets (c, wi, cell))
        continue;
      for (guint m = c->wall_cell_start[wi]; m < c->wall_cell_start[wi + 1]; m++)
        if (c->wall_cells[m] != cell)
          enter_cell (r, c->wall_cells[m], &wc, step, depth, -1, TRUE);
    }
}

static void
traverse (DvRun *r)
{
  PlCuller *c = r->c;
  const PlScene *s = c->scene;
  while (c->stack.n > 0)
    {
      PlDvFrame *f = &c->stack.v[c->stack.n - 1];
      guint cell = c->visits.v[f->visit].cell;
      guint j = c->cell_portal_start[cell] + f->k;
      if (j >= c->cell_portal_start[cell + 1])
        {
          if (f->portal_in >= 0)
            c->portal_on_path[f->portal_in] = 0;
          c->stack.n--;
          continue;
        }
      f->k++;
      const PlCullPortal *p = &c->cell_portals[j];
      if (c->portal_on_path[p->portal] || p->other == G_MAXUINT)
        continue;
      r->out->stats.portals_tested++;
      if (!pl_scene_portal_passable (s, p->portal))
        continue;
      /* Copy what enter_cell() needs: pushing may move the arrays. */
      const PlDvVisit *vis = &c->visits.v[f->visit];
      PlWedge nw;
      gboolean cut;
      if (p->stair)
        {
          const PlCell *fp = &s->cells.v[p->footprint];
          cut = pl_wedge_narrow_polygon (&vis->wedge, fp->polygon.v, fp->polygon.n, &nw);
        }
      else
        cut = pl_wedge_narrow_segment (&vis->wedge, p->a, p->b, &nw);
      if (cut)
        enter_cell (r, p->other, &nw, vis->step, f->depth + 1, (gint) p->portal, FALSE);
    }
}

/* Polygon level */

/* Back-face test against the eye in 3D, on the triangle's geometric normal
 * (the winding GL culls by). Culled only when the eye is behind the plane by
 * more than 1e-6 m plus 2^-22 of the coordinates' magnitude: the vertices are
 * floats and the GPU decides the facing in single precision, so a plane
 * within a few float ulps of the eye may be drawn as front-facing (this is
 * also the 2D reference's tolerance). No square root. */
static inline gboolean
tri_front (const float *p0, const float *p1, const float *p2, PlVec3 eye)
{
  double ax = (double) p1[0] - p0[0], ay = (double) p1[1] - p0[1], az = (double) p1[2] - p0[2];
  double bx = (double) p2[0] - p0[0], by = (double) p2[1] - p0[1], bz = (double) p2[2] - p0[2];
  double nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
  double ex = eye.x - p0[0], ey = eye.y - p0[1], ez = eye.z - p0[2];
  double d = nx * ex + ny * ey + nz * ez;
  if (d >= 0)
    return TRUE;
  double mag = MAX (MAX (fabs (eye.x), fabs (eye.y)), fabs (eye.z)) +
               MAX (MAX (fabs (p0[0]), fabs (p0[1])), fabs (p0[2]));
  double tol = 1e-6 + 0x1p-22 * mag;
  return d * d <= tol * tol * (nx * nx + ny * ny + nz * nz);
}

/* Tests the triangles of range `tris` against the wedges of c->wedge_list and
 * the back-face test; survivors go to out->polygons. Returns how many
 * survived. A point of a triangle can only be seen along a ray that reaches
 * the cell it lies in, so with `by_cell` a wedge admits a triangle only when
 * the triangle's plan bounds also meet the bounds of the wedge's cell (door
 * leaves and objects that reach into several cells); a triangle meeting none
 * of those cells is tested against every wedge (conservative). */
static guint
test_triangles (DvRun *r, PlRange tris, PlVec3 eye, gboolean by_cell)
{
  PlCuller *c = r->c;
  const PlModel *m = c->model;
  const PlVertex *vx = m->mesh.vertices.v;
  const guint32 *ix = m->mesh.indices.v;
  const PlDvSeen *seen = c->wedge_list.v;
  guint nw = c->wedge_list.n, kept = 0;
  gboolean any_full = FALSE;
  for (guint k = 0; k < nw; k++)
    any_full |= seen[k].wedge->full && !by_cell;
  for (guint t = tris.first; t < tris.first + tris.count; t++)
    {
      const float *p0 = vx[ix[3 * t]].position, *p1 = vx[ix[3 * t + 1]].position,
                  *p2 = vx[ix[3 * t + 2]].position;
      r->out->stats.polygons_tested++;
      if (!tri_front (p0, p1, p2, eye))
        continue;
      gboolean in = any_full;
      if (!in)
        {
          const PlVec2 pts[3] = { { p0[0], p0[1] }, { p1[0], p1[1] }, { p2[0], p2[1] } };
          PlBox2 tb = pl_box2_empty ();
          for (guint k = 0; k < 3; k++)
            pl_box2_add (&tb, pts[k]);
          gboolean in_some_cell = FALSE;
          for (guint k = 0; k < nw && !in; k++)
            {
              if (by_cell && !pl_box2_overlaps (&tb, seen[k].cell_bounds))
                continue;
              in_some_cell = TRUE;
              in = pl_wedge_meets_polygon (seen[k].wedge, pts, 3);
            }
          for (guint k = 0; k < nw && !in && !in_some_cell; k++)
            in = pl_wedge_meets_polygon (seen[k].wedge, pts, 3);
        }
      if (in)
        {
          PL_ARRAY_APPEND (r->out->polygons, t);
          kept++;
        }
    }
  r->out->stats.polygons_accepted += kept;
  return kept;
}

static inline void
list_wedge (PlCuller *c, guint visit)
{
  PlDvSeen *e = PL_ARRAY_PUSH (c->wedge_list);
  e->wedge = &c->visits.v[visit].wedge;
  e->cell_bounds = &c->scene->cells.v[c->visits.v[visit].cell].bounds;
}

static void
list_cell_wedges (PlCuller *c, guint cell)
{
  if (cell >= c->n_cells || c->cell_stamp[cell] != c->stamp)
    return;
  for (gint v = c->cell_head[cell]; v >= 0; v = c->visits.v[v].next)
    list_wedge (c, (guint) v);
}

/* Appends the triangles of `tris` that face the eye to out->polygons. */
static guint
front_triangles (DvRun *r, PlRange tris, PlVec3 eye)
{
  const PlModel *m = r->c->model;
  const PlVertex *vx = m->mesh.vertices.v;
  const guint32 *ix = m->mesh.indices.v;
  guint kept = 0;
  for (guint t = tris.first; t < tris.first + tris.count; t++)
    {
      r->out->stats.polygons_tested++;
      if (tri_front (vx[ix[3 * t]].position, vx[ix[3 * t + 1]].position, vx[ix[3 * t + 2]].position, eye))
        {
          PL_ARRAY_APPEND (r->out->polygons, t);
          kept++;
        }
    }
  return kept;
}

static void
polygon_pass (DvRun *r, PlVec3 eye)
{
  const PlVec3 view_eye = eye;
  PlCuller *c = r->c;
  const PlModel *m = c->model;
  PlVisibleSet *out = r->out;

  for (guint i = 0; i < c->visited_cells.n; i++)
    {
      guint cell = c->visited_cells.v[i];
      c->wedge_list.n = 0;
      list_cell_wedges (c, cell);
      test_triangles (r, m->cell_tris[cell], eye, FALSE);
    }
  for (guint i = 0; i < c->drawn_doors.n; i++)
    {
      guint o = c->drawn_doors.v[i];
      c->wedge_list.n = 0;
      list_cell_wedges (c, c->door_cells[2 * o]);
      list_cell_wedges (c, c->door_cells[2 * o + 1]);
      if (test_triangles (r, m->door_tris[o], eye, TRUE) == 0)
        pl_bitset_unset (&out->doors, o);
    }
  /* Objects wholly inside a wedge skip the wedge test but not the back-face
   * test: about half of a closed mesh faces away, and culling it here is one
   * dot product per triangle (paper §5 gets it from the lighting dot product). */
  for (guint i = 0; i < c->accepted_objects.n; i++)
    out->stats.polygons_accepted += front_triangles (r, m->object_tris[c->accepted_objects.v[i]], view_eye);
  out->stats.objects_accepted = c->accepted_objects.n;
  for (guint i = 0; i < c->partial_objects.n; i++)
    {
      guint o = c->partial_objects.v[i];
      if (c->obj_state[o] != PL_OBJ_PARTIAL)
        continue;
      c->wedge_list.n = 0;
      for (gint p = c->obj_partial[o]; p >= 0; p = c->partials.v[p].next)
        list_wedge (c, c->partials.v[p].visit);
      if (test_triangles (r, m->object_tris[o], eye, TRUE) > 0)
        out->stats.objects_accepted++;
    }
  out->stats.triangles_drawn += out->polygons.n;
}

/* Door leaves stand between their two cells: listed when either was visited. */
static void
collect_doors (DvRun *r)
{
  PlCuller *c = r->c;
  for (guint i = 0; i < c->visited_cells.n; i++)
    {
      guint cell = c->visited_cells.v[i];
      for (guint k = c->cell_door_start[cell]; k < c->cell_door_start[cell + 1]; k++)
        {
          guint o = c->cell_doors[k];
          if (c->door_stamp[o] == c->stamp)
            continue;
          c->door_stamp[o] = c->stamp;
          PL_ARRAY_APPEND (c->drawn_doors, o);
          pl_bitset_set (&r->out->doors, o);
        }
    }
}

void
_pl_dv_run (PlCuller *c, gboolean polygon_level, const PlView *view, const PlWedge *wedge,
            const guint *eye_cells, guint n, PlVisibleSet *out, PlDvTrace *trace)
{
  DvRun r = { c, polygon_level, out, trace, view->storey };
  _pl_culler_next_stamp (c);
  c->visits.n = c->stack.n = 0;
  c->visited_cells.n = c->accepted_objects.n = c->partial_objects.n = 0;
  c->partials.n = c->drawn_doors.n = 0;

  /* Every start cell is registered before any is expanded, so a start cell
   * reached through a portal is recognised as covered by its own start. The
   * stack is empty here, so no portal is marked. */
  const PlScene *s = c->scene;
  PlVec2 eye = pl_vec2 (view->eye.x, view->eye.y);
  for (guint e = 0; e < n; e++)
    {
      const PlCell *cell = &s->cells.v[eye_cells[e]];
      /* Cells beside a wall the eye stands in, but out of view, add nothing. */
      gboolean holds_eye = pl_convex_contains (cell->polygon.v, cell->polygon.n, eye) >= 0;
      if (holds_eye || pl_wedge_meets_polygon (wedge, cell->polygon.v, cell->polygon.n))
        enter_cell (&r, eye_cells[e], wedge, -1, 0, -1, !holds_eye);
    }
  traverse (&r);
  collect_doors (&r);

  out->polygon_level = polygon_level;
  if (polygon_level)
    {
      polygon_pass (&r, view->eye);
      return;
    }
  for (guint i = 0; i < c->visited_cells.n; i++)
    out->stats.triangles_drawn += _pl_culler_cell_tris (c, c->visited_cells.v[i]);
  for (guint i = 0; i < c->accepted_objects.n; i++)
    {
      guint o = c->accepted_objects.v[i];
      pl_bitset_set (&out->objects, o);
      out->stats.triangles_drawn += _pl_culler_object_tris (c, o);
    }
  out->stats.objects_accepted = c->accepted_objects.n;
  for (guint i = 0; i < c->drawn_doors.n; i++)
    out->stats.triangles_drawn += _pl_culler_door_tris (c, c->drawn_doors.v[i]);
}
