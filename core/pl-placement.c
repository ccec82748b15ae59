/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-placement"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-placement.h"
#include "pl-catalog.h"
#include "pl-geom.h"

G_DEFINE_QUARK (pl-placement-error-quark, pl_placement_error)

/* Search steps (metres): sampling back towards the start, the refinement
 * that ends it, ring spacing around a target and the search radius. */
#define STEP_BACK   0.02
#define STEP_FINE   0.001
#define RING_STEP   0.1
#define SEARCH_MAX  3.0
/* Heights within this of a supporting top count as resting on it. */
#define REST_TOL    1e-4

static PlPlacementPiece
piece_of_object (const PlScene *scene, guint object)
{
  const PlObject *o = &scene->objects.v[object];
  PlPlacementPiece p = { o->type, o->storey, pl_vec2 (o->position.x, o->position.y), o->yaw, o->scale };
  return p;
}

/* Footprint corners of a rectangle of half sizes (hx, hy) turned by yaw around c. */
static void
rect_corners (PlVec2 c, double hx, double hy, double yaw, gboolean mirrored, PlVec2 fp[4])
{
  double cs = cos (yaw), sn = sin (yaw);
  const double corners[4][2] = { { -hx, -hy }, { hx, -hy }, { hx, hy }, { -hx, hy } };
  for (guint k = 0; k < 4; k++)
    {
      guint j = mirrored ? 3 - k : k;
      fp[k] = pl_vec2 (c.x + corners[j][0] * cs - corners[j][1] * sn,
                       c.y + corners[j][0] * sn + corners[j][1] * cs);
    }
}

void
pl_placement_footprint (const PlScene *scene, const PlPlacementPiece *piece, PlVec2 fp[4])
{
  const PlFurnitureType *t = pl_catalog_get (scene->catalog, piece->type);
  gboolean mirrored = (piece->scale.x < 0) != (piece->scale.y < 0);
  rect_corners (piece->center, t->half_extent.x * piece->scale.x, t->half_extent.y * piece->scale.y,
                piece->yaw, mirrored, fp);
}

/* The footprint shrunk by PL_PLACEMENT_EPS on every side, counter-clockwise
 * whatever the scale's signs: what collision tests use. FALSE when the piece
 * is thinner than twice the tolerance (it cannot collide with anything). */
static gboolean
shrunk_footprint (const PlScene *scene, const PlPlacementPiece *piece, PlVec2 fp[4])
{
  const PlFurnitureType *t = pl_catalog_get (scene->catalog, piece->type);
  double hx = fabs (t->half_extent.x * piece->scale.x) - PL_PLACEMENT_EPS;
  double hy = fabs (t->half_extent.y * piece->scale.y) - PL_PLACEMENT_EPS;
  if (!(hx > 0 && hy > 0))
    return FALSE;
  rect_corners (piece->center, hx, hy, piece->yaw, FALSE, fp);
  return TRUE;
}

static double
piece_height (const PlScene *scene, const PlPlacementPiece *piece)
{
  return pl_catalog_get (scene->catalog, piece->type)->height * fabs (piece->scale.z);
}

/* TRUE when plan point q lies on the supporting top of object o (closed). */
static gboolean
top_contains (const PlScene *scene, const PlObject *o, PlVec2 q)
{
  const PlFurnitureType *t = pl_catalog_get (scene->catalog, o->type);
  double hx = t->top_half_extent.x * fabs (o->scale.x), hy = t->top_half_extent.y * fabs (o->scale.y);
  double cs = cos (o->yaw), sn = sin (o->yaw);
  double dx = q.x - o->position.x, dy = q.y - o->position.y;
  double lx = dx * cs + dy * sn, ly = -dx * sn + dy * cs;
  return fabs (lx) <= hx && fabs (ly) <= hy;
}

static double
top_z (const PlScene *scene, const PlObject *o)
{
  const PlFurnitureType *t = pl_catalog_get (scene->catalog, o->type);
  return o->position.z + t->top_height * fabs (o->scale.z);
}

static gboolean
can_support (const PlScene *scene, const PlObject *o)
{
  return pl_catalog_get (scene->catalog, o->type)->top_height > 0;
}

double
pl_placement_rest_z (const PlScene *scene, const PlPlacementPiece *piece,
                     const PlBitset *ignore, gint *support)
{
  const PlFurnitureType *t = pl_catalog_get (scene->catalog, piece->type);
  double area = 4 * fabs (t->half_extent.x * piece->scale.x * t->half_extent.y * piece->scale.y);
  double z = pl_scene_floor_z (scene, piece->storey);
  gint best = -1;
  for (guint i = 0; i < scene->objects.n; i++)
    {
      const PlObject *o = &scene->objects.v[i];
      if (o->storey != piece->storey || (ignore && pl_bitset_get (ignore, i)) || !can_support (scene, o))
        continue;
      if (piece->center.x < o->box.min.x || piece->center.x > o->box.max.x ||
          piece->center.y < o->box.min.y || piece->center.y > o->box.max.y)
        continue;
      const PlFurnitureType *ot = pl_catalog_get (scene->catalog, o->type);
      double top_area = 4 * ot->top_half_extent.x * fabs (o->scale.x) * ot->top_half_extent.y * fabs (o->scale.y);
      if (area > top_area || !top_contains (scene, o, piece->center))
        continue;
      double tz = top_z (scene, o);
      if (tz > z)
        {
          z = tz;
          best = (gint) i;
        }
    }
  if (support)
    *support = best;
  return z;
}

static gboolean
box_overlaps_fp (const PlBox2 *b, const PlVec2 fp[4])
{
  PlBox2 fb = pl_box2_empty ();
  for (guint k = 0; k < 4; k++)
    pl_box2_add (&fb, fp[k]);
  return pl_box2_overlaps (b, &fb);
}

/* The solid of a wall in the plan: its centre line widened to its thickness,
 * counter-clockwise. FALSE for a wall of no length. */
static gboolean
wall_rect (const PlWall *w, PlVec2 r[4])
{
  PlVec2 d = pl_vec2_sub (w->b, w->a);
  double len = hypot (d.x, d.y);
  if (!(len > 0))
    return FALSE;
  double ht = MAX (w->thickness / 2, PL_PLACEMENT_EPS);
  PlVec2 n = pl_vec2 (-d.y / len * ht, d.x / len * ht);
  r[0] = pl_vec2_sub (w->a, n);
  r[1] = pl_vec2_sub (w->b, n);
  r[2] = pl_vec2_add (w->b, n);
  r[3] = pl_vec2_add (w->a, n);
  return TRUE;
}

gboolean
pl_placement_collides (const PlScene *scene, const PlPlacementPiece *piece, double z,
                       const PlBitset *ignore, PlPlacementHit *hit)
{
  PlPlacementHit dummy;
  PlVec2 fp[4];
  if (hit == NULL)
    hit = &dummy;
  hit->kind = PL_HIT_NONE;
  hit->index = 0;
  if (!shrunk_footprint (scene, piece, fp))
    return FALSE;
  double z1 = z + piece_height (scene, piece);

  for (guint k = 0; k < 4; k++)
    {
      guint cell;
      if (pl_scene_locate (scene, piece->storey, fp[k], &cell, 1) == 0)
        {
          hit->kind = PL_HIT_OUTSIDE;
          return TRUE;
        }
    }

  double floor_z = pl_scene_floor_z (scene, piece->storey);
  PlBox2 fb = pl_box2_empty ();
  for (guint k = 0; k < 4; k++)
    pl_box2_add (&fb, fp[k]);
  for (guint i = 0; i < scene->walls.n; i++)
    {
      const PlWall *w = &scene->walls.v[i];
      PlVec2 r[4];
      if (w->storey != piece->storey || !wall_rect (w, r))
        continue;
      if (!(z < floor_z + w->height - PL_PLACEMENT_EPS && floor_z < z1 - PL_PLACEMENT_EPS))
        continue;
      if (box_overlaps_fp (&fb, r) && pl_convex_overlap (fp, 4, r, 4))
        {
          hit->kind = PL_HIT_WALL;
          hit->index = i;
          return TRUE;
        }
    }

  for (guint i = 0; i < scene->objects.n; i++)
    {
      const PlObject *o = &scene->objects.v[i];
      if (o->storey != piece->storey || (ignore && pl_bitset_get (ignore, i)))
        continue;
      if (!(z < o->box.max.z - PL_PLACEMENT_EPS && o->box.min.z < z1 - PL_PLACEMENT_EPS))
        continue;
      PlBox2 ob = { { o->box.min.x, o->box.min.y }, { o->box.max.x, o->box.max.y } };
      if (pl_box2_overlaps (&ob, &fb) && pl_convex_overlap (fp, 4, o->footprint, 4))
        {
          hit->kind = PL_HIT_OBJECT;
          hit->index = i;
          return TRUE;
        }
    }
  return FALSE;
}

/* Objects resting directly on `object`. */
static void
direct_dependents (const PlScene *scene, guint object, const PlBitset *skip, PlObjectList *out)
{
  const PlObject *s = &scene->objects.v[object];
  if (!can_support (scene, s))
    return;
  double tz = top_z (scene, s);
  for (guint i = 0; i < scene->objects.n; i++)
    {
      const PlObject *o = &scene->objects.v[i];
      if (i == object || o->storey != s->storey || (skip && pl_bitset_get (skip, i)))
        continue;
      if (fabs (o->position.z - tz) <= REST_TOL &&
          top_contains (scene, s, pl_vec2 (o->position.x, o->position.y)))
        PL_ARRAY_APPEND (*out, i);
    }
}

static int
cmp_guint (gconstpointer a, gconstpointer b)
{
  guint x = *(const guint *) a, y = *(const guint *) b;
  return x < y ? -1 : x > y;
}

void
pl_placement_dependents (const PlScene *scene, guint object, PlObjectList *out)
{
  PlBitset seen;
  out->n = 0;
  g_return_if_fail (object < scene->objects.n);
  pl_bitset_init (&seen, scene->objects.n);
  pl_bitset_set (&seen, object);
  /* Breadth first: `out` doubles as the queue. */
  direct_dependents (scene, object, &seen, out);
  for (guint k = 0; k < out->n; k++)
    pl_bitset_set (&seen, out->v[k]);
  for (guint head = 0; head < out->n; head++)
    {
      guint before = out->n;
      direct_dependents (scene, out->v[head], &seen, out);
      for (guint k = before; k < out->n; k++)
        pl_bitset_set (&seen, out->v[k]);
    }
  pl_bitset_clear (&seen);
  qsort (out->v, out->n, sizeof (guint), cmp_guint);
}

typedef struct {
  const PlScene   *scene;
  PlPlacementPiece piece;
  const PlBitset  *ignore;
  double           z;
} Probe;

/* Places the probe's piece at q: TRUE when it rests there free of collision. */
static gboolean
probe_try (Probe *p, PlVec2 q)
{
  p->piece.center = q;
  p->z = pl_placement_rest_z (p->scene, &p->piece, p->ignore, NULL);
  return !pl_placement_collides (p->scene, &p->piece, p->z, p->ignore, NULL);
}

/* The free place nearest to `target` on rings around it; the probe holds it. */
static gboolean
probe_rings (Probe *p, PlVec2 target)
{
  if (probe_try (p, target))
    return TRUE;
  for (double r = RING_STEP; r <= SEARCH_MAX + 1e-9; r += RING_STEP)
    {
      guint n = MAX (8u, (guint) ceil (2 * G_PI * r / RING_STEP));
      for (guint k = 0; k < n; k++)
        {
          double a = 2 * G_PI * k / n;
          if (probe_try (p, pl_vec2 (target.x + r * cos (a), target.y + r * sin (a))))
            return TRUE;
        }
    }
  return FALSE;
}

/* Samples from `target` back towards `start` (at most SEARCH_MAX) for the
 * first free place, then bisects between it and the last blocked sample. */
static gboolean
probe_back (Probe *p, PlVec2 target, PlVec2 start)
{
  PlVec2 d = pl_vec2_sub (start, target);
  double len = hypot (d.x, d.y);
  if (!(len > 0))
    return FALSE;
  double reach = MIN (len, SEARCH_MAX);
  double blocked = 0;
  for (double s = STEP_BACK; ; s += STEP_BACK)
    {
      s = MIN (s, reach);
      if (probe_try (p, pl_vec2_lerp (target, start, s / len)))
        {
          double lo = blocked, hi = s;
          while (hi - lo > STEP_FINE)
            {
              double mid = (lo + hi) / 2;
              if (probe_try (p, pl_vec2_lerp (target, start, mid / len)))
                hi = mid;
              else
                lo = mid;
            }
          return probe_try (p, pl_vec2_lerp (target, start, hi / len));
        }
      blocked = s;
      if (s >= reach)
        return FALSE;
    }
}

static gboolean
check_object_index (const PlScene *scene, guint object, GError **error)
{
  if (object < scene->objects.n && scene->objects.v[object].type < pl_catalog_n_types (scene->catalog))
    return TRUE;
  g_set_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_INDEX, "objects[%u]: no such object", object);
  return FALSE;
}

/* The set {object} ∪ its dependents, and the dependents' list. */
static void
moving_set (const PlScene *scene, guint object, PlBitset *set, PlObjectList *deps)
{
  pl_placement_dependents (scene, object, deps);
  pl_bitset_init (set, scene->objects.n);
  pl_bitset_set (set, object);
  for (guint k = 0; k < deps->n; k++)
    pl_bitset_set (set, deps->v[k]);
}

gboolean
pl_placement_move (const PlScene *scene, guint object, PlVec2 target, PlPoseArray *out, GError **error)
{
  out->n = 0;
  if (!check_object_index (scene, object, error))
    return FALSE;
  const PlObject *o = &scene->objects.v[object];
  PlObjectList deps = { 0 };
  PlBitset set;
  moving_set (scene, object, &set, &deps);

  Probe p = { scene, piece_of_object (scene, object), &set, 0 };
  PlVec2 start = pl_vec2 (o->position.x, o->position.y);
  gboolean ok = probe_try (&p, target) || probe_back (&p, target, start) || probe_rings (&p, target);
  if (ok)
    {
      PlVec3 pos = pl_vec3 (p.piece.center.x, p.piece.center.y, p.z);
      PlVec3 delta = pl_vec3_sub (pos, o->position);
      PlObjectPose pose = { object, pos, o->yaw };
      PL_ARRAY_APPEND (*out, pose);
      for (guint k = 0; k < deps.n; k++)
        {
          const PlObject *d = &scene->objects.v[deps.v[k]];
          PlObjectPose dp = { deps.v[k], pl_vec3_add (d->position, delta), d->yaw };
          PL_ARRAY_APPEND (*out, dp);
        }
    }
  else
    g_set_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_COLLISION,
                 "objects[%u]: no free place within %.0f m of (%.2f, %.2f)", object, SEARCH_MAX,
                 target.x, target.y);
  pl_bitset_clear (&set);
  PL_ARRAY_CLEAR (deps);
  return ok;
}

gboolean
pl_placement_rotate (const PlScene *scene, guint object, double delta_yaw, PlPoseArray *out, GError **error)
{
  out->n = 0;
  if (!check_object_index (scene, object, error))
    return FALSE;
  const PlObject *o = &scene->objects.v[object];
  PlObjectList deps = { 0 };
  PlBitset set;
  moving_set (scene, object, &set, &deps);

  PlPlacementPiece piece = piece_of_object (scene, object);
  /* Keep yaw in (-pi, pi] so repeated turns never grow it without bound. */
  piece.yaw = remainder (o->yaw + delta_yaw, 2 * G_PI);
  gboolean ok = !pl_placement_collides (scene, &piece, o->position.z, &set, NULL);
  if (ok)
    {
      PlObjectPose pose = { object, o->position, piece.yaw };
      PL_ARRAY_APPEND (*out, pose);
      double cs = cos (delta_yaw), sn = sin (delta_yaw);
      for (guint k = 0; k < deps.n; k++)
        {
          const PlObject *d = &scene->objects.v[deps.v[k]];
          double dx = d->position.x - o->position.x, dy = d->position.y - o->position.y;
          PlObjectPose dp = { deps.v[k],
                              pl_vec3 (o->position.x + dx * cs - dy * sn, o->position.y + dx * sn + dy * cs,
                                       d->position.z),
                              remainder (d->yaw + delta_yaw, 2 * G_PI) };
          PL_ARRAY_APPEND (*out, dp);
        }
    }
  else
    g_set_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_COLLISION,
                 "objects[%u]: no room to turn here", object);
  pl_bitset_clear (&set);
  PL_ARRAY_CLEAR (deps);
  return ok;
}

gboolean
pl_placement_find_free (const PlScene *scene, PlPlacementPiece *piece, double *z, GError **error)
{
  if (piece->type >= pl_catalog_n_types (scene->catalog) || piece->storey >= scene->storeys.n)
    {
      g_set_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_INDEX,
                   "no furniture type %u or storey %u", piece->type, piece->storey);
      return FALSE;
    }
  guint cell;
  if (pl_scene_locate (scene, piece->storey, piece->center, &cell, 1) == 0)
    {
      g_set_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_OUTSIDE,
                   "(%.2f, %.2f) is outside the building", piece->center.x, piece->center.y);
      return FALSE;
    }
  Probe p = { scene, *piece, NULL, 0 };
  if (!probe_rings (&p, piece->center))
    {
      g_set_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_COLLISION,
                   "no free place within %.0f m of (%.2f, %.2f)", SEARCH_MAX, piece->center.x, piece->center.y);
      return FALSE;
    }
  piece->center = p.piece.center;
  *z = p.z;
  return TRUE;
}

void
pl_placement_fall (const PlScene *scene, guint object, PlPoseArray *out)
{
  out->n = 0;
  g_return_if_fail (object < scene->objects.n);
  PlObjectList all = { 0 };
  PlObjectList direct = { 0 };
  PlObjectList carried = { 0 };
  PlBitset gone, done;
  moving_set (scene, object, &gone, &all);
  pl_bitset_init (&done, scene->objects.n);
  direct_dependents (scene, object, NULL, &direct);

  for (guint k = 0; k < direct.n; k++)
    {
      guint d = direct.v[k];
      if (pl_bitset_get (&done, d))
        continue;
      /* Nothing that is itself falling can catch it. */
      PlPlacementPiece piece = piece_of_object (scene, d);
      double dz = pl_placement_rest_z (scene, &piece, &gone, NULL) - scene->objects.v[d].position.z;
      pl_placement_dependents (scene, d, &carried);
      PL_ARRAY_APPEND (carried, d);
      for (guint j = 0; j < carried.n; j++)
        {
          guint c = carried.v[j];
          if (pl_bitset_get (&done, c))
            continue;
          pl_bitset_set (&done, c);
          const PlObject *co = &scene->objects.v[c];
          PlObjectPose pose = { c, pl_vec3 (co->position.x, co->position.y, co->position.z + dz), co->yaw };
          PL_ARRAY_APPEND (*out, pose);
        }
    }
  pl_bitset_clear (&gone);
  pl_bitset_clear (&done);
  PL_ARRAY_CLEAR (all);
  PL_ARRAY_CLEAR (direct);
  PL_ARRAY_CLEAR (carried);
}
