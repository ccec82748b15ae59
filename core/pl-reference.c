/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-reference.c: the reference object, object hulls, queries against the
 * visibility region of a view and the truly visible sets (see pl-reference.h
 * for the definitions and the one tolerance). */
#define G_LOG_DOMAIN "pl-reference"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-reference-private.h"
#include "pl-pvs-private.h"
#include "pl-catalog.h"
#include "pl-geom.h"

PlReference *
pl_reference_new (const PlScene *scene, const PlModel *model)
{
  g_return_val_if_fail (scene != NULL && model != NULL, NULL);
  PlReference *ref = g_new0 (PlReference, 1);
  ref->scene = scene;
  ref->model = model;
  pl_bitset_init (&ref->poly_bits, pl_model_n_triangles (model));
  pl_bitset_init (&ref->poly_objects, scene->objects.n);
  pl_bitset_init (&ref->truth_tri_objects, scene->objects.n);
  return ref;
}

void
pl_reference_free (PlReference *ref)
{
  if (ref == NULL)
    return;
  _pl_reference_free_storeys (ref);
  g_free (ref->object_hull);
  g_free (ref->object_hull_start);
  PL_ARRAY_CLEAR (ref->vsegs);
  PL_ARRAY_CLEAR (ref->events);
  PL_ARRAY_CLEAR (ref->active);
  PL_ARRAY_CLEAR (ref->pieces);
  PL_ARRAY_CLEAR (ref->tmp);
  pl_bitset_clear (&ref->poly_bits);
  pl_bitset_clear (&ref->poly_objects);
  pl_bitset_clear (&ref->truth_tri_objects);
  g_free (ref);
}

double
pl_reference_eps (const PlReference *ref)
{
  _pl_reference_prepare ((PlReference *) ref);
  return ref->eps_geom;
}

void
pl_reference_result_init (PlReferenceResult *r, const PlScene *scene, const PlModel *model)
{
  memset (r, 0, sizeof *r);
  pl_bitset_init (&r->cells, scene->cells.n);
  pl_bitset_init (&r->objects, scene->objects.n);
  pl_bitset_init (&r->doors, scene->openings.n);
  pl_bitset_init (&r->triangle_bits, pl_model_n_triangles (model));
}

void
pl_reference_result_clear (PlReferenceResult *r)
{
  pl_bitset_clear (&r->cells);
  pl_bitset_clear (&r->objects);
  pl_bitset_clear (&r->doors);
  pl_bitset_clear (&r->triangle_bits);
  PL_ARRAY_CLEAR (r->triangles);
}

gboolean
pl_reference_piece (const PlReference *ref, guint i, PlVec2 *v, guint *n, guint *storey)
{
  if (i >= ref->pieces.n)
    return FALSE;
  const RefPiece *p = &ref->pieces.v[i];
  for (guint k = 0; k < p->n; k++)
    v[k] = pl_vec2_add (p->v[k], ref->eye);
  *n = p->n;
  *storey = p->storey;
  return TRUE;
}

/* Object hulls: the convex hull of each object's projected mesh, built from
 * the catalog mesh (local, small coordinates) and the object's transform in
 * double precision, so that it does not inherit the model's float rounding
 * far from the origin. Same transform as pl_mesh_append_transformed(). */

static void
prepare_hulls (PlReference *ref)
{
  const PlScene *s = ref->scene;
  guint n = MIN (ref->model->n_objects, s->objects.n);
  guint n_types = pl_catalog_n_types (s->catalog);
  g_free (ref->object_hull);
  g_free (ref->object_hull_start);
  ref->object_hull_start = g_new0 (guint, n + 1);
  /* Local hull per type. */
  guint *tstart = g_new0 (guint, n_types + 1);
  PL_ARRAY (PlVec2) local = { 0 };
  PL_ARRAY (PlVec2) pts = { 0 };
  for (guint t = 0; t < n_types; t++)
    {
      const PlMesh *mesh = &pl_catalog_get (s->catalog, t)->mesh;
      pts.n = 0;
      for (guint k = 0; k < mesh->vertices.n; k++)
        PL_ARRAY_APPEND (pts, pl_vec2 (mesh->vertices.v[k].position[0], mesh->vertices.v[k].position[1]));
      local.v = pl_array_reserve (local.v, &local.cap, local.n + 2 * pts.n + 1, sizeof (PlVec2));
      local.n += _pl_convex_hull (pts.v, pts.n, local.v + local.n);
      tstart[t + 1] = local.n;
    }
  PL_ARRAY (PlVec2) all = { 0 };
  for (guint o = 0; o < n; o++)
    {
      const PlObject *ob = &s->objects.v[o];
      pts.n = 0;
      if (ob->type < n_types)
        {
          double c = cos (ob->yaw), sn = sin (ob->yaw);
          for (guint k = tstart[ob->type]; k < tstart[ob->type + 1]; k++)
            {
              double x = local.v[k].x * ob->scale.x, y = local.v[k].y * ob->scale.y;
              PL_ARRAY_APPEND (pts, pl_vec2 (ob->position.x + x * c - y * sn, ob->position.y + x * sn + y * c));
            }
        }
      all.v = pl_array_reserve (all.v, &all.cap, all.n + 2 * pts.n + 1, sizeof (PlVec2));
      all.n += _pl_convex_hull (pts.v, pts.n, all.v + all.n);
      ref->object_hull_start[o + 1] = all.n;
    }
  ref->object_hull = all.v;
  g_free (tstart);
  PL_ARRAY_CLEAR (local);
  PL_ARRAY_CLEAR (pts);
}

/* ---- queries ---- */

/* How a shape meets the region (see pl-reference.h):
 * AREAL: its interior overlaps the region's, by at least eps (clipped
 * against each piece shrunk by eps; touching along an edge or at a point,
 * which no pixel can show, is not meeting);
 * CLOSED: it comes within eps of the closed region (vertical faces, which
 * lie along the region's boundary where they occlude). On the near side of a
 * stair layer both ask for eps past the entry line: the rays go on over the
 * other storey from where they enter, exclusive. */
enum { MEET_AREAL, MEET_CLOSED };

static guint
clip_piece (PlReference *ref, const PlVec2 *q, guint nq, const RefPiece *piece, double slack_eps, PlVec2 **res)
{
  guint cap = nq + 8;
  ref->tmp.v = pl_array_reserve (ref->tmp.v, &ref->tmp.cap, 2 * cap, sizeof (PlVec2));
  PlVec2 *a = ref->tmp.v, *b = ref->tmp.v + cap;
  memcpy (a, q, nq * sizeof *q);
  guint n = nq;
  for (guint k = 0; k < piece->n && n > 0; k++)
    {
      PlVec2 p0 = piece->v[k], e = pl_vec2_sub (piece->v[(k + 1) % piece->n], p0);
      double len = sqrt (pl_vec2_dot (e, e));
      if (!(len > 0))
        continue;
      /* Edges 0 and 2 are rays from the eye (the wedge's bounds or directions
       * between pieces): exact geometry, so the scene's eps_geom; edge 1 is
       * the occluder, where float faces meet double walls: the caller's eps. */
      double e_k = k == 1 ? slack_eps : copysign (MIN (fabs (slack_eps), ref->eps_geom), slack_eps);
      double slack = (piece->n == 4 && k == 3 ? -fabs (slack_eps) : e_k) * len;
      guint m = 0;
      for (guint i = 0; i < n; i++)
        {
          PlVec2 c = a[i], d = a[(i + 1) % n];
          double sc = pl_vec2_cross (e, pl_vec2_sub (c, p0)) + slack;
          double sd = pl_vec2_cross (e, pl_vec2_sub (d, p0)) + slack;
          if (sc >= 0)
            b[m++] = c;
          if ((sc >= 0) != (sd >= 0) && n > 1)
            b[m++] = pl_vec2_lerp (c, d, sc / (sc - sd));
        }
      PlVec2 *t = a;
      a = b, b = t;
      n = m;
    }
  *res = a;
  return n;
}

static gboolean
clip_meets (PlReference *ref, const PlVec2 *q, guint nq, const RefPiece *piece, double eps, int mode)
{
  PlVec2 *res;
  /* A piece whose far side has shrunk to a point (a sliver of rounding
   * width) is the segment from the eye, with no area: edges of zero length
   * would otherwise leave a strip of clipping half-planes unbounded. */
  for (guint k = 0; k < piece->n; k++)
    {
      PlVec2 a = piece->v[k], b = piece->v[(k + 1) % piece->n];
      PlVec2 d = pl_vec2_sub (b, a);
      double scale = MAX (pl_vec2_dot (a, a), pl_vec2_dot (b, b));
      if (pl_vec2_dot (d, d) <= 1e-24 * scale)
        {
          if (mode == MEET_AREAL || piece->n == 4)
            return FALSE;
          /* The segment from the apex to the far side. */
          PlVec2 e0 = piece->v[0], e1 = k == 0 ? piece->v[2] : piece->v[1];
          double e2 = eps * eps;
          for (guint i = 0; i < nq; i++)
            if (pl_point_segment_dist2 (e0, e1, q[i]) <= e2 ||
                pl_segments_intersect (e0, e1, q[i], q[(i + 1) % nq]))
              return TRUE;
          return FALSE;
        }
    }
  if (mode == MEET_AREAL)
    return clip_piece (ref, q, nq, piece, -eps, &res) > 0;
  if (clip_piece (ref, q, nq, piece, 0, &res) > 0)
    return TRUE;
  if (piece->n == 4)
    return FALSE;
  /* Within eps of the occluder side of a layer-0 piece (its edge 1; the
   * rays from the eye are exact and were clipped above): point-to-segment
   * distances both ways. */
  double e2 = eps * eps;
  PlVec2 f0 = piece->v[1], f1 = piece->v[2];
  for (guint i = 0; i < nq; i++)
    if (pl_point_segment_dist2 (f0, f1, q[i]) <= e2)
      return TRUE;
  for (guint i = 0; i < nq; i++)
    if (pl_point_segment_dist2 (q[i], q[(i + 1) % nq], f0) <= e2 ||
        pl_point_segment_dist2 (q[i], q[(i + 1) % nq], f1) <= e2)
      return TRUE;
  return FALSE;
}

/* The pieces of layer li whose angular range may overlap [lo, hi]. */
static void
layer_range (const PlReference *ref, guint li, double lo, double hi, guint *first, guint *last)
{
  guint a = ref->layer_first[li], b = ref->layer_first[li + 1];
  /* First piece with a1 >= lo. */
  while (a < b)
    {
      guint mid = (a + b) / 2;
      if (ref->pieces.v[mid].a1 < lo)
        a = mid + 1;
      else
        b = mid;
    }
  *first = a;
  b = ref->layer_first[li + 1];
  while (b > a && ref->pieces.v[b - 1].a0 > hi)
    b--;
  *last = b;
}

typedef struct {
  PlVec2 *q;
  guint   n;
  double  lo, hi;     /* widened angular range */
  gboolean wrap;      /* test every piece */
  double  rmax;
} Query;

static void
query_init (PlReference *ref, const PlVec2 *p, guint n, double eps, PlVec2 *q, Query *out)
{
  out->q = q;
  out->n = n;
  out->wrap = FALSE;
  out->rmax = 0;
  double rmin = G_MAXDOUBLE, lo = G_MAXDOUBLE, hi = -G_MAXDOUBLE;
  double a_first = 0;
  for (guint i = 0; i < n; i++)
    {
      q[i] = pl_vec2_sub (p[i], ref->eye);
      double r = sqrt (pl_vec2_dot (q[i], q[i]));
      rmin = MIN (rmin, r);
      out->rmax = MAX (out->rmax, r);
      double a = _pl_reference_angle (ref, q[i]);
      if (i == 0)
        a_first = a;
      /* Unwrap relative to the first vertex: a convex shape not around the
       * eye spans less than pi. */
      double d = remainder (a - a_first, 2 * G_PI);
      lo = MIN (lo, a_first + d);
      hi = MAX (hi, a_first + d);
    }
  if (!(rmin > 4 * eps) || hi - lo >= G_PI - 1e-6 || n == 0)
    {
      out->wrap = TRUE;
      return;
    }
  double widen = 1e-7 + 4 * eps / rmin;
  out->lo = lo - widen;
  out->hi = hi + widen;
}

static gboolean
query_layer (PlReference *ref, const Query *qu, guint li, double eps, int mode)
{
  guint f, l;
  if (qu->wrap)
    {
      f = ref->layer_first[li], l = ref->layer_first[li + 1];
      for (guint k = f; k < l; k++)
        if (clip_meets (ref, qu->q, qu->n, &ref->pieces.v[k], eps, mode))
          return TRUE;
      return FALSE;
    }
  /* The range may sit on either side of the sweep's angle origin. */
  for (int shift = -1; shift <= 1; shift++)
    {
      double lo = qu->lo + shift * 2 * G_PI, hi = qu->hi + shift * 2 * G_PI;
      layer_range (ref, li, lo, hi, &f, &l);
      for (guint k = f; k < l; k++)
        if (clip_meets (ref, qu->q, qu->n, &ref->pieces.v[k], eps, mode))
          return TRUE;
    }
  return FALSE;
}

/* TRUE when the convex polygon p[0..n) of `storey` meets the region (mode as above). */
static gboolean
meets_storey (PlReference *ref, const PlVec2 *p, guint n, guint storey, double eps, int mode)
{
  PlVec2 stack_q[32];
  PlVec2 *q = n <= G_N_ELEMENTS (stack_q) ? stack_q : g_new (PlVec2, n);
  Query qu;
  query_init (ref, p, n, eps, q, &qu);
  gboolean hit = FALSE;
  for (guint li = 0; li < ref->n_layers && !hit; li++)
    if (ref->layers[li].storey == storey)
      hit = query_layer (ref, &qu, li, eps, mode);
  if (q != stack_q)
    g_free (q);
  return hit;
}

/* TRUE when the convex polygon p lies wholly inside the eye storey's first
 * layer (then every triangle inside it meets the region). */
static gboolean
inside_first_layer (PlReference *ref, const PlVec2 *p, guint n, double eps)
{
  if (ref->n_layers == 0 || n == 0 || n > 32)
    return FALSE;
  if (!ref->wedge.full)
    for (guint i = 0; i < n; i++)
      if (pl_orient2d (ref->eye, ref->wedge.right_pt, p[i]) < 0 ||
          pl_orient2d (ref->eye, ref->wedge.left_pt, p[i]) > 0)
        return FALSE;
  PlVec2 q[32];
  Query qu;
  query_init (ref, p, n, eps, q, &qu);
  if (qu.wrap)
    return FALSE;
  gboolean any = FALSE;
  for (int shift = -1; shift <= 1; shift++)
    {
      guint f, l;
      layer_range (ref, 0, qu.lo + shift * 2 * G_PI, qu.hi + shift * 2 * G_PI, &f, &l);
      for (guint k = f; k < l; k++)
        {
          if (!(qu.rmax < ref->pieces.v[k].far_min - eps))
            return FALSE;
          any = TRUE;
        }
    }
  return any;
}

static void
tri_points (const PlModel *m, guint t, PlVec2 *p, PlVec3 *v)
{
  for (guint k = 0; k < 3; k++)
    {
      const float *pos = m->mesh.vertices.v[m->mesh.indices.v[3 * t + k]].position;
      p[k] = pl_vec2 (pos[0], pos[1]);
      v[k] = pl_vec3 (pos[0], pos[1], pos[2]);
    }
}

/* The eye is not strictly behind the triangle's plane: its signed distance
 * to the plane through the three float vertices (the geometry exactly as
 * drawn), with the normal of their counter-clockwise order computed in
 * double, is at least -eps_geom: only double rounding is in doubt here. */
static gboolean
tri_faces_eye (const PlReference *ref, const PlVec3 *v)
{
  PlVec3 n = pl_vec3_cross (pl_vec3_sub (v[1], v[0]), pl_vec3_sub (v[2], v[0]));
  double len = sqrt (pl_vec3_dot (n, n));
  if (!(len > 0))
    return TRUE;
  return pl_vec3_dot (n, pl_vec3_sub (ref->eye3, v[0])) >= -ref->eps_geom * len;
}

/* Whether triangle t's plan projection meets the region: a vertical face
 * projects to a segment, tested CLOSED after shortening it by 4 eps at each
 * end (so a face hidden inside a solid does not count for touching the
 * region at its end); any other triangle is AREAL. */
static gboolean
tri_meets (PlReference *ref, const PlVec2 *p, guint storey)
{
  double eps = ref->eps_tri;
  double area2 = fabs (pl_vec2_cross (pl_vec2_sub (p[1], p[0]), pl_vec2_sub (p[2], p[0])));
  double longest = 0;
  guint ia = 0, ib = 1;
  for (guint i = 0; i < 3; i++)
    {
      double d = pl_vec2_dot (pl_vec2_sub (p[(i + 1) % 3], p[i]), pl_vec2_sub (p[(i + 1) % 3], p[i]));
      if (d > longest)
        longest = d, ia = i, ib = (i + 1) % 3;
    }
  longest = sqrt (longest);
  if (area2 > 2 * eps * longest)
    return meets_storey (ref, p, 3, storey, eps, MEET_AREAL);
  PlVec2 seg[2];
  if (longest > 8 * eps)
    {
      PlVec2 d = pl_vec2_scale (pl_vec2_sub (p[ib], p[ia]), 4 * eps / longest);
      seg[0] = pl_vec2_add (p[ia], d);
      seg[1] = pl_vec2_sub (p[ib], d);
    }
  else
    seg[0] = seg[1] = pl_vec2_lerp (p[ia], p[ib], 0.5);
  return meets_storey (ref, seg, 2, storey, eps, MEET_CLOSED);
}

static void
add_triangles (PlReference *ref, PlRange r, guint storey, gboolean inside, PlReferenceResult *out)
{
  for (guint t = r.first; t < r.first + r.count; t++)
    {
      PlVec2 p[3];
      PlVec3 v[3];
      tri_points (ref->model, t, p, v);
      if (!tri_faces_eye (ref, v))
        continue;
      if (!inside && !tri_meets (ref, p, storey))
        continue;
      pl_bitset_set (&out->triangle_bits, t);
      PL_ARRAY_APPEND (out->triangles, t);
    }
}

static gboolean
storey_in_view (const PlReference *ref, guint storey)
{
  for (guint li = 0; li < ref->n_layers; li++)
    if (ref->layers[li].storey == storey)
      return TRUE;
  return FALSE;
}

void
pl_reference_run (PlReference *ref, const PlView *view, PlReferenceResult *out)
{
  const PlScene *s = ref->scene;
  const PlModel *m = ref->model;
  gboolean was_ready = ref->ready && ref->revision == s->revision;
  _pl_reference_prepare (ref);
  if (!was_ready || ref->object_hull_start == NULL)
    prepare_hulls (ref);
  ref->eye3 = view->eye;
  ref->eye = pl_vec2 (view->eye.x, view->eye.y);
  pl_wedge_from_view (view, &ref->wedge);
  _pl_reference_sweep (ref, view->storey);

  pl_bitset_reset (&out->cells);
  pl_bitset_reset (&out->objects);
  pl_bitset_reset (&out->doors);
  pl_bitset_reset (&out->triangle_bits);
  out->triangles.n = 0;
  out->n_objects = 0;
  out->n_pieces = ref->pieces.n;

  guint n_cells = MIN (s->cells.n, m->n_cells);
  for (guint c = 0; c < n_cells; c++)
    {
      const PlCell *cell = &s->cells.v[c];
      if (!storey_in_view (ref, cell->storey))
        continue;
      if (meets_storey (ref, cell->polygon.v, cell->polygon.n, cell->storey, ref->eps_geom, MEET_AREAL))
        pl_bitset_set (&out->cells, c);
      else if (!meets_storey (ref, cell->polygon.v, cell->polygon.n, cell->storey, ref->eps_tri, MEET_CLOSED))
        continue;
      add_triangles (ref, m->cell_tris[c], cell->storey, FALSE, out);
    }

  guint n_open = MIN (s->openings.n, m->n_openings);
  PL_ARRAY (PlVec2) pts = { 0 };
  PL_ARRAY (PlVec2) hull = { 0 };
  for (guint i = 0; i < n_open; i++)
    {
      PlRange vr = m->door_verts[i];
      const PlOpening *op = &s->openings.v[i];
      if (m->door_tris[i].count == 0 || vr.count == 0 || op->wall >= s->walls.n)
        continue;
      guint storey = s->walls.v[op->wall].storey;
      if (!storey_in_view (ref, storey))
        continue;
      pts.n = 0;
      for (guint k = 0; k < vr.count; k++)
        {
          const float *pos = m->mesh.vertices.v[vr.first + k].position;
          PL_ARRAY_APPEND (pts, pl_vec2 (pos[0], pos[1]));
        }
      hull.v = pl_array_reserve (hull.v, &hull.cap, 2 * pts.n + 1, sizeof (PlVec2));
      guint nh = _pl_convex_hull (pts.v, pts.n, hull.v);
      if (!meets_storey (ref, hull.v, nh, storey, ref->eps_tri, MEET_AREAL))
        continue;
      pl_bitset_set (&out->doors, i);
      add_triangles (ref, m->door_tris[i], storey, FALSE, out);
    }
  PL_ARRAY_CLEAR (pts);
  PL_ARRAY_CLEAR (hull);

  guint n_obj = MIN (s->objects.n, m->n_objects);
  PlWedge *w = &ref->wedge;
  for (guint o = 0; o < n_obj; o++)
    {
      const PlObject *ob = &s->objects.v[o];
      if (!storey_in_view (ref, ob->storey))
        continue;
      /* Cheap rejection: nothing outside the wedge is visible. The box is
       * grown by eps_tri so float vertices just outside it still count. */
      PlBox2 box = { { ob->box.min.x - ref->eps_tri, ob->box.min.y - ref->eps_tri },
                     { ob->box.max.x + ref->eps_tri, ob->box.max.y + ref->eps_tri } };
      const PlVec2 *h = ref->object_hull + ref->object_hull_start[o];
      guint nh = ref->object_hull_start[o + 1] - ref->object_hull_start[o];
      PlBox2 hb = pl_box2_empty ();
      for (guint k = 0; k < nh; k++)
        pl_box2_add (&hb, h[k]);
      hb.min.x -= ref->eps_tri, hb.min.y -= ref->eps_tri, hb.max.x += ref->eps_tri, hb.max.y += ref->eps_tri;
      if (nh == 0 || (!w->full && !pl_wedge_meets_box (w, &hb) && !pl_wedge_meets_box (w, &box)))
        continue;
      if (!meets_storey (ref, h, nh, ob->storey, ref->eps_geom, MEET_AREAL))
        continue;
      pl_bitset_set (&out->objects, o);
      out->n_objects++;
      gboolean inside = ob->storey == view->storey && inside_first_layer (ref, h, nh, ref->eps_tri);
      add_triangles (ref, m->object_tris[o], ob->storey, inside, out);
    }
}

