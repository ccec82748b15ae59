/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-reference-sweep.c: the angular sweep that turns the occluders of
 * pl-reference-walls.c into the visibility region of one view (see
 * pl-reference.h).
 *
 * Occluder segments (and the edges of stair footprints) are split once per
 * scene revision at every proper crossing, so within one elementary angular
 * interval — between two consecutive event directions of the view — the
 * segments it crosses keep their order along every ray: the nearest one at
 * the interval's middle is the nearest throughout, and the region in that
 * interval is a convex piece (a triangle from the eye, or a quadrilateral
 * between a stair entry and the far occluder). Directions are ordered by
 * angle, with exact orientation deciding between directions closer than
 * 1e-9 rad, and exactly collinear events form one direction, so no sliver of
 * zero width ever appears between them. */
#define G_LOG_DOMAIN "pl-reference"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-reference-private.h"
#include "pl-geom.h"

#define MAX_PIECE_SPAN (G_PI / 4)

/* ---- the sweep ---- */

double
_pl_reference_angle (const PlReference *ref, PlVec2 d)
{
  double a = atan2 (pl_vec2_cross (ref->ref_dir, d), pl_vec2_dot (ref->ref_dir, d));
  if (ref->wedge.full && a < 0)
    a += 2 * G_PI;
  return a;
}

static int
cmp_event (gconstpointer pa, gconstpointer pb, gpointer data)
{
  const RefEvent *a = pa, *b = pb;
  const PlReference *ref = data;
  if (fabs (a->ang - b->ang) > 1e-9)
    return a->ang < b->ang ? -1 : 1;
  int o = pl_orient2d (ref->eye, a->abs, b->abs);
  if (o != 0)
    return o > 0 ? -1 : 1;
  return 0;
}

static gboolean
same_direction (const PlReference *ref, const RefEvent *a, const RefEvent *b)
{
  return fabs (a->ang - b->ang) <= 1e-9 && pl_orient2d (ref->eye, a->abs, b->abs) == 0;
}

static void
add_event (PlReference *ref, double ang, PlVec2 pt, PlVec2 abs, gint seg, gboolean start)
{
  RefEvent *e = PL_ARRAY_PUSH (ref->events);
  e->ang = ang, e->pt = pt, e->abs = abs, e->seg = seg, e->start = start;
}

/* Adds the view segment s→e (absolute, s clockwise of e seen from the eye),
 * clipped to the wedge, with its events. */
static void
add_view_seg (PlReference *ref, PlVec2 s, PlVec2 e, guint storey, guint8 kind, guint tag)
{
  PlVec2 rs = pl_vec2_sub (s, ref->eye), re = pl_vec2_sub (e, ref->eye);
  double as = _pl_reference_angle (ref, rs), ae = _pl_reference_angle (ref, re);
  PlVec2 rb = ref->wedge.full ? ref->ref_dir : ref->wedge.right;
  PlVec2 rb_abs = ref->wedge.full ? pl_vec2_add (ref->eye, ref->ref_dir) : ref->wedge.right_pt;
  PlVec2 lb = ref->wedge.full ? ref->ref_dir : ref->wedge.left;
  PlVec2 lb_abs = ref->wedge.full ? rb_abs : ref->wedge.left_pt;
  struct { double a0, a1; gboolean clip0, clip1; } part[2];
  guint np = 0;
  if (ref->wedge.full)
    {
      if (ae > as)
        part[np++] = (typeof (part[0])) { as, ae, FALSE, FALSE };
      else
        {
          part[np++] = (typeof (part[0])) { as, 2 * G_PI, FALSE, TRUE };
          part[np++] = (typeof (part[0])) { 0, ae, TRUE, FALSE };
        }
    }
  else
    {
      if (ae < as)
        ae += 2 * G_PI;
      double a0 = MAX (as, 0), a1 = MIN (ae, ref->width);
      if (a1 > a0)
        part[np++] = (typeof (part[0])) { a0, a1, as < 0, ae > ref->width };
    }
  for (guint k = 0; k < np; k++)
    {
      if (!(part[k].a1 > part[k].a0))
        continue;
      ViewSeg *v = PL_ARRAY_PUSH (ref->vsegs);
      v->s = rs, v->e = re, v->storey = storey, v->kind = kind, v->tag = tag, v->state = 0;
      gint idx = ref->vsegs.n - 1;
      if (part[k].clip0)
        add_event (ref, 0, rb, rb_abs, idx, TRUE);
      else
        add_event (ref, part[k].a0, rs, s, idx, TRUE);
      if (part[k].clip1)
        add_event (ref, ref->width, lb, lb_abs, idx, FALSE);
      else
        add_event (ref, part[k].a1, re, e, idx, FALSE);
    }
}

/* Distance along the unit direction m to the line of view segment v (G_MAXDOUBLE when parallel or behind). */
static double
seg_distance (const ViewSeg *v, PlVec2 m)
{
  PlVec2 w = pl_vec2_sub (v->e, v->s);
  double den = pl_vec2_cross (m, w);
  if (den == 0)
    return G_MAXDOUBLE;
  double t = pl_vec2_cross (v->s, w) / den;
  return t > 0 && isfinite (t) ? t : G_MAXDOUBLE;
}

/* The point where the ray along d meets the line of view segment `seg`,
 * or the far circle when seg < 0. */
static PlVec2
hit_point (const PlReference *ref, gint seg, PlVec2 d)
{
  double dl = sqrt (pl_vec2_dot (d, d));
  PlVec2 u = pl_vec2_scale (d, 1.0 / dl);
  if (seg < 0)
    return pl_vec2_scale (u, ref->far_r);
  const ViewSeg *v = &ref->vsegs.v[seg];
  double t = seg_distance (v, u);
  if (t == G_MAXDOUBLE)
    {
      /* Along the segment's own direction (rounding): take the nearer end. */
      return pl_vec2_dot (v->s, v->s) < pl_vec2_dot (v->e, v->e) ? v->s : v->e;
    }
  return pl_vec2_scale (u, MIN (t, ref->far_r));
}

static double
origin_segment_dist (PlVec2 a, PlVec2 b)
{
  return sqrt (pl_point_segment_dist2 (a, b, pl_vec2 (0, 0)));
}

static void
emit_piece (PlReference *ref, guint li, PlVec2 d0, PlVec2 d1, double a0, double a1)
{
  RefLayer *L = &ref->layers[li];
  gint last = ref->last_piece[li];
  if (last >= 0)
    {
      RefPiece *p = &ref->pieces.v[last];
      /* Same near and far lines, contiguous: grow the previous piece. */
      if (p->a1 == a0 && p->layer == li && a1 - p->a0 <= (L->far < 0 ? MAX_PIECE_SPAN : G_PI / 2) &&
          L->far == p->far_seg && L->near == p->near_seg)
        {
          PlVec2 f1 = hit_point (ref, L->far, d1);
          if (p->n == 3)
            p->v[2] = f1;
          else
            {
              p->v[2] = f1;
              p->v[3] = hit_point (ref, L->near, d1);
            }
          p->a1 = a1;
          p->far_min = origin_segment_dist (p->v[1], p->v[2]);
          return;
        }
    }
  RefPiece *p = PL_ARRAY_PUSH (ref->pieces);
  p->storey = L->storey;
  p->layer = li;
  p->a0 = a0, p->a1 = a1;
  p->far_seg = L->far;
  p->near_seg = L->near;
  if (L->near < 0)
    {
      p->n = 3;
      p->v[0] = pl_vec2 (0, 0);
      p->v[1] = hit_point (ref, L->far, d0);
      p->v[2] = hit_point (ref, L->far, d1);
      p->near_max = 0;
    }
  else
    {
      p->n = 4;
      p->v[0] = hit_point (ref, L->near, d0);
      p->v[1] = hit_point (ref, L->far, d0);
      p->v[2] = hit_point (ref, L->far, d1);
      p->v[3] = hit_point (ref, L->near, d1);
      p->near_max = sqrt (MAX (pl_vec2_dot (p->v[0], p->v[0]), pl_vec2_dot (p->v[3], p->v[3])));
    }
  p->far_min = origin_segment_dist (p->v[1], p->v[2]);
  ref->last_piece[li] = ref->pieces.n - 1;
}

/* Nearest active segment of `storey` and `kind` (and `tag` for stairs) along
 * the unit direction m beyond distance `beyond`; -1 when none. */
static gint
nearest (const PlReference *ref, guint storey, guint8 kind, guint tag, PlVec2 m, double beyond, double *t_out)
{
  gint best = -1;
  double bt = G_MAXDOUBLE;
  for (guint k = 0; k < ref->active.n; k++)
    {
      guint i = ref->active.v[k];
      const ViewSeg *v = &ref->vsegs.v[i];
      if (v->storey != storey || v->kind != kind || (kind == REF_SEG_STAIR && v->tag != tag))
        continue;
      double t = seg_distance (v, m);
      if (t > beyond && t < bt)
        bt = t, best = (gint) i;
    }
  *t_out = bt;
  return best;
}

/* One elementary interval between directions d0 and d1 (angles a0 < a1). */
static void
do_interval (PlReference *ref, PlVec2 d0, PlVec2 d1, double a0, double a1)
{
  PlVec2 u0 = pl_vec2_scale (d0, 1.0 / sqrt (pl_vec2_dot (d0, d0)));
  PlVec2 u1 = pl_vec2_scale (d1, 1.0 / sqrt (pl_vec2_dot (d1, d1)));
  PlVec2 m = pl_vec2_add (u0, u1);
  double ml = sqrt (pl_vec2_dot (m, m));
  if (!(ml > 0))
    return;
  m = pl_vec2_scale (m, 1.0 / ml);
  for (guint li = 0; li < ref->n_layers; li++)
    {
      RefLayer *L = &ref->layers[li];
      L->valid = FALSE;
      if (L->parent < 0)
        {
          L->t_start = 0;
          L->near = -1;
        }
      else
        {
          const RefLayer *P = &ref->layers[L->parent];
          if (!P->valid)
            continue;
          double t_enter = 0;
          gint near = -1;
          if (!L->eye_inside)
            {
              near = nearest (ref, P->storey, REF_SEG_STAIR, L->enter_tag, m, 0, &t_enter);
              if (near < 0)
                continue;
            }
          /* The ray must reach the footprint before its own storey stops it
           * (doubtful: it does). */
          if (t_enter > P->t_end * (1 + 1e-9) + ref->eps_geom)
            continue;
          if (P->t_start > t_enter)
            t_enter = P->t_start, near = P->near;
          L->t_start = t_enter;
          L->near = near;
        }
      /* Occluders exactly at the start are not in front of the ray's way on. */
      double beyond = L->t_start > 0 ? L->t_start * (1 + 1e-9) + ref->eps_geom : 0;
      double t_end;
      L->far = nearest (ref, L->storey, REF_SEG_OCCLUDER, 0, m, beyond, &t_end);
      L->t_end = L->far < 0 ? G_MAXDOUBLE : t_end;
      L->valid = TRUE;
      emit_piece (ref, li, d0, d1, a0, a1);
    }
}

static void
interval (PlReference *ref, PlVec2 d0, PlVec2 d1, double a0, double a1)
{
  if (!(a1 > a0))
    {
      /* Distinct directions whose angles rounded equal: still a real sliver. */
      do_interval (ref, d0, d1, a0, a0);
      return;
    }
  guint k = (guint) ceil ((a1 - a0) / MAX_PIECE_SPAN);
  if (k <= 1)
    {
      do_interval (ref, d0, d1, a0, a1);
      return;
    }
  PlVec2 prev = d0;
  double pa = a0;
  for (guint i = 1; i <= k; i++)
    {
      double a = a0 + (a1 - a0) * i / k;
      PlVec2 d = i == k ? d1 : pl_vec2 (ref->ref_dir.x * cos (a) - ref->ref_dir.y * sin (a),
                                        ref->ref_dir.x * sin (a) + ref->ref_dir.y * cos (a));
      do_interval (ref, prev, d, pa, a);
      prev = d, pa = a;
    }
}

static void
setup_layers (PlReference *ref, guint eye_storey)
{
  const PlScene *s = ref->scene;
  ref->n_layers = 1;
  ref->layers[0] = (RefLayer) { .storey = eye_storey, .parent = -1, .portal = -1 };
  for (guint li = 0; li < ref->n_layers; li++)
    for (guint p = 0; p < s->portals.n && ref->n_layers < REF_MAX_LAYERS; p++)
      {
        const PlPortal *po = &s->portals.v[p];
        if (po->kind != PL_PORTAL_STAIR || po->cell[0] >= s->cells.n || po->cell[1] >= s->cells.n)
          continue;
        /* Never back through a portal already on this layer's chain. */
        gboolean used = FALSE;
        for (gint a = (gint) li; a >= 0 && !used; a = ref->layers[a].parent)
          used = ref->layers[a].portal == (gint) p;
        if (used)
          continue;
        for (guint k = 0; k < 2; k++)
          {
            const PlCell *from = &s->cells.v[po->cell[k]], *to = &s->cells.v[po->cell[1 - k]];
            if (from->storey != ref->layers[li].storey || to->storey >= ref->n_storeys ||
                ref->n_layers >= REF_MAX_LAYERS)
              continue;
            if (!ref->wedge.full && !pl_wedge_meets_polygon (&ref->wedge, from->polygon.v, from->polygon.n))
              continue;
            RefLayer *L = &ref->layers[ref->n_layers++];
            *L = (RefLayer) { .storey = to->storey, .parent = (gint) li, .portal = (gint) p,
                              .enter_tag = 2 * p + k };
            L->eye_inside = li == 0 && pl_convex_contains (from->polygon.v, from->polygon.n, ref->eye) >= 0;
          }
      }
}

static void
gather_segments (PlReference *ref)
{
  guint done[REF_MAX_LAYERS];
  guint n_done = 0;
  for (guint li = 0; li < ref->n_layers; li++)
    {
      guint st = ref->layers[li].storey;
      gboolean seen = FALSE;
      for (guint k = 0; k < n_done; k++)
        seen = seen || done[k] == st;
      if (seen || st >= ref->n_storeys)
        continue;
      done[n_done++] = st;
      const RefStorey *rs = &ref->storeys[st];
      /* On another storey than the eye's, a solid standing where the eye is
       * in plan is not one the eye stands in: it stays opaque, so its edges
       * that turn their backs on the eye occlude too. */
      guint inside[8], n_inside = 0;
      if (st != ref->layers[0].storey)
        for (guint k = 0; k < rs->rects.n && n_inside < G_N_ELEMENTS (inside); k++)
          if (pl_convex_contains (rs->rects.v[k].p, 4, ref->eye) >= 0)
            inside[n_inside++] = k + 1;
      for (guint i = 0; i < rs->segs.n; i++)
        {
          const RefSeg *g = &rs->segs.v[i];
          if (n_inside > 0 && g->kind == REF_SEG_OCCLUDER && pl_orient2d (g->a, g->b, ref->eye) > 0)
            {
              gboolean mine = FALSE;
              for (guint k = 0; k < n_inside; k++)
                mine = mine || inside[k] == g->tag;
              if (mine)
                add_view_seg (ref, g->a, g->b, st, g->kind, g->tag);
              continue;
            }
          if (g->kind == REF_SEG_STAIR)
            {
              gboolean wanted = FALSE;
              for (guint l2 = 1; l2 < ref->n_layers && !wanted; l2++)
                wanted = ref->layers[l2].enter_tag == g->tag && !ref->layers[l2].eye_inside &&
                         ref->layers[ref->layers[l2].parent].storey == st;
              if (!wanted)
                continue;
            }
          /* Occluders face the eye from their right; footprints are entered
           * through the edges that have the eye outside. */
          if (pl_orient2d (g->a, g->b, ref->eye) >= 0)
            continue;
          add_view_seg (ref, g->b, g->a, st, g->kind, g->tag);
        }
    }
}

static void
sort_pieces_by_layer (PlReference *ref)
{
  guint count[REF_MAX_LAYERS + 1] = { 0 };
  for (guint i = 0; i < ref->pieces.n; i++)
    count[ref->pieces.v[i].layer + 1]++;
  for (guint l = 0; l < REF_MAX_LAYERS; l++)
    count[l + 1] += count[l];
  memcpy (ref->layer_first, count, sizeof count);
  RefPiece *sorted = g_new (RefPiece, MAX (ref->pieces.n, 1u));
  for (guint i = 0; i < ref->pieces.n; i++)
    sorted[count[ref->pieces.v[i].layer]++] = ref->pieces.v[i];
  memcpy (ref->pieces.v, sorted, ref->pieces.n * sizeof *sorted);
  g_free (sorted);
}

void
_pl_reference_sweep (PlReference *ref, guint eye_storey)
{
  ref->vsegs.n = ref->events.n = ref->active.n = ref->pieces.n = 0;
  for (guint l = 0; l < REF_MAX_LAYERS; l++)
    ref->last_piece[l] = -1;
  if (ref->wedge.full)
    {
      ref->ref_dir = pl_vec2 (1, 0);
      ref->width = 2 * G_PI;
    }
  else
    {
      double l = sqrt (pl_vec2_dot (ref->wedge.right, ref->wedge.right));
      ref->ref_dir = pl_vec2_scale (ref->wedge.right, 1.0 / l);
      ref->width = ref->wedge.ray ? 0 : _pl_reference_angle (ref, ref->wedge.left);
      if (ref->width < 0)
        ref->width += 2 * G_PI;
    }
  /* Far circle: beyond every cell of every storey. */
  double dx = MAX (fabs (ref->bounds.min.x - ref->eye.x), fabs (ref->bounds.max.x - ref->eye.x));
  double dy = MAX (fabs (ref->bounds.min.y - ref->eye.y), fabs (ref->bounds.max.y - ref->eye.y));
  ref->far_r = 2 * hypot (dx, dy) + 1;
  memset (ref->layer_first, 0, sizeof ref->layer_first);
  if (eye_storey >= ref->n_storeys || ref->width <= 0)
    {
      ref->n_layers = 0;
      return;
    }
  setup_layers (ref, eye_storey);
  gather_segments (ref);

  PlVec2 rb = ref->wedge.full ? ref->ref_dir : ref->wedge.right;
  PlVec2 rb_abs = ref->wedge.full ? pl_vec2_add (ref->eye, ref->ref_dir) : ref->wedge.right_pt;
  add_event (ref, 0, rb, rb_abs, -1, TRUE);
  add_event (ref, ref->width, ref->wedge.full ? rb : ref->wedge.left,
             ref->wedge.full ? rb_abs : ref->wedge.left_pt, -1, FALSE);
  g_qsort_with_data (ref->events.v, ref->events.n, sizeof (RefEvent), cmp_event, ref);

  gboolean started = FALSE;
  guint i = 0;
  while (i < ref->events.n)
    {
      guint j = i + 1;
      while (j < ref->events.n && same_direction (ref, &ref->events.v[i], &ref->events.v[j]))
        j++;
      gboolean stop = FALSE;
      for (guint k = i; k < j; k++)
        {
          RefEvent *e = &ref->events.v[k];
          if (e->seg < 0)
            {
              if (e->start)
                started = TRUE;
              else
                stop = TRUE;
              continue;
            }
          ViewSeg *v = &ref->vsegs.v[e->seg];
          if (!e->start)
            {
              if (v->state == 1)
                for (guint a = 0; a < ref->active.n; a++)
                  if (ref->active.v[a] == (guint) e->seg)
                    {
                      ref->active.v[a] = ref->active.v[--ref->active.n];
                      break;
                    }
              v->state = 2;
            }
        }
      for (guint k = i; k < j; k++)
        {
          RefEvent *e = &ref->events.v[k];
          if (e->seg >= 0 && e->start && ref->vsegs.v[e->seg].state == 0)
            {
              ref->vsegs.v[e->seg].state = 1;
              PL_ARRAY_APPEND (ref->active, (guint) e->seg);
            }
        }
      if (stop || j >= ref->events.n)
        break;
      if (started)
        interval (ref, ref->events.v[i].pt, ref->events.v[j].pt, ref->events.v[i].ang, ref->events.v[j].ang);
      i = j;
    }
  sort_pieces_by_layer (ref);
}
