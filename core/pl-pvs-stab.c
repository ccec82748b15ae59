/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-pvs-stab.c: does a line stab a sequence of oriented portals? (Teller & Séquin, in 2D)
 *
 * A line stabs portals with left endpoints L and right endpoints R, in the
 * order of a cell sequence, exactly when it has every L on its closed left
 * and every R on its closed right (the cells are convex, so the order comes
 * for free). That is weak linear separability of the two point sets, which
 * for convex hulls H(L), H(R) holds exactly when one of the lines through an
 * edge of H(L) or H(R) separates them (separating axis theorem; a hull that
 * is a segment contributes its own line in both directions, two single
 * points are always separable). So instead of a numeric linear program the
 * test is a handful of orientation predicates on the input points, each
 * exact: there is no tolerance, and a line through endpoints (touching)
 * counts as stabbing, which decides every degenerate case as visible. */
#define G_LOG_DOMAIN "pl-pvs"
#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "pl-pvs-private.h"
#include "pl-geom.h"

static int
cmp_xy (const void *pa, const void *pb)
{
  const PlVec2 *a = pa, *b = pb;
  if (a->x != b->x)
    return a->x < b->x ? -1 : 1;
  if (a->y != b->y)
    return a->y < b->y ? -1 : 1;
  return 0;
}

guint
_pl_convex_hull (const PlVec2 *p, guint n, PlVec2 *out)
{
  if (n == 0)
    return 0;
  /* Sort a copy in place at the end of out's room, then build the chains. */
  PlVec2 stack_pts[64];
  PlVec2 *s = n <= G_N_ELEMENTS (stack_pts) ? stack_pts : g_new (PlVec2, n);
  memcpy (s, p, n * sizeof *p);
  if (n <= 32)
    /* Small sets (the usual case): insertion sort beats qsort's overhead. */
    for (guint i = 1; i < n; i++)
      for (guint j = i; j > 0 && cmp_xy (&s[j], &s[j - 1]) < 0; j--)
        {
          PlVec2 t = s[j];
          s[j] = s[j - 1];
          s[j - 1] = t;
        }
  else
    qsort (s, n, sizeof *s, cmp_xy);
  guint m = 0;
  /* Drop exact duplicates first so a single repeated point gives a one-point hull. */
  guint u = 1;
  for (guint i = 1; i < n; i++)
    if (s[i].x != s[u - 1].x || s[i].y != s[u - 1].y)
      s[u++] = s[i];
  if (u == 1)
    {
      out[0] = s[0];
      if (s != stack_pts)
        g_free (s);
      return 1;
    }
  for (guint i = 0; i < u; i++)
    {
      while (m >= 2 && pl_orient2d (out[m - 2], out[m - 1], s[i]) <= 0)
        m--;
      out[m++] = s[i];
    }
  guint lower = m + 1;
  for (guint i = u - 1; i-- > 0;)
    {
      while (m >= lower && pl_orient2d (out[m - 2], out[m - 1], s[i]) <= 0)
        m--;
      out[m++] = s[i];
    }
  m--; /* the last point repeats the first */
  if (s != stack_pts)
    g_free (s);
  return m;
}

/* TRUE when every point of q[0..n) lies on the closed right of the directed line a→b. */
static gboolean
all_right (PlVec2 a, PlVec2 b, const PlVec2 *q, guint n)
{
  for (guint i = 0; i < n; i++)
    if (pl_orient2d (a, b, q[i]) > 0)
      return FALSE;
  return TRUE;
}

/* Some line through an edge of hull h (size nh) keeps h on its closed left
 * and all of q on its closed right; it is written to e[0]→e[1]. A segment
 * hull is tried both ways. */
static gboolean
edge_separates (const PlVec2 *h, guint nh, const PlVec2 *q, guint nq, PlVec2 *e)
{
  if (nh == 2)
    {
      for (guint k = 0; k < 2; k++)
        if (all_right (h[k], h[1 - k], q, nq))
          {
            e[0] = h[k], e[1] = h[1 - k];
            return TRUE;
          }
      return FALSE;
    }
  for (guint i = 0; i < nh; i++)
    if (all_right (h[i], h[(i + 1) % nh], q, nq))
      {
        e[0] = h[i], e[1] = h[(i + 1) % nh];
        return TRUE;
      }
  return FALSE;
}

gboolean
_pl_stab_separable_hulls (const PlVec2 *hl, guint nhl, const PlVec2 *hr, guint nhr, PlVec2 *line)
{
  PlVec2 e[2];
  gboolean ok = FALSE;
  if (nhl == 0 || nhr == 0)
    {
      e[0] = nhl ? hl[0] : nhr ? hr[0] : pl_vec2 (0, 0);
      e[1] = pl_vec2 (e[0].x + 1, e[0].y);
      ok = TRUE;
    }
  else if (nhl == 1 && nhr == 1)
    {
      /* Through r, turned clockwise from the direction to l: l on the left. */
      PlVec2 d = pl_vec2_sub (hl[0], hr[0]);
      if (d.x == 0 && d.y == 0)
        d = pl_vec2 (0, -1);
      e[0] = hr[0];
      e[1] = pl_vec2 (hr[0].x + d.y, hr[0].y - d.x);
      ok = TRUE;
    }
  /* An edge u→w of H(L) with H(L) on its left: R must be on its closed right.
   * An edge u→w of H(R) with H(R) on its left: L must be on its closed right;
   * the reversed line w→u then has L on the left and R on the right. */
  else if (nhl >= 2 && edge_separates (hl, nhl, hr, nhr, e))
    ok = TRUE;
  else if (nhr >= 2 && edge_separates (hr, nhr, hl, nhl, e))
    {
      PlVec2 t = e[0];
      e[0] = e[1], e[1] = t;
      ok = TRUE;
    }
  if (ok && line)
    line[0] = e[0], line[1] = e[1];
  return ok;
}

gboolean
_pl_stab_feasible (const PlVec2 *L, guint nl, const PlVec2 *R, guint nr, PlVec2 *scratch, PlVec2 *line)
{
  PlVec2 *hl = scratch, *hr = scratch + 2 * nl + 2;
  guint nhl = _pl_convex_hull (L, nl, hl);
  guint nhr = _pl_convex_hull (R, nr, hr);
  return _pl_stab_separable_hulls (hl, nhl, hr, nhr, line);
}

/* The set of lines stabbing (L, R) is connected, so one of them meets the
 * convex polygon g exactly when some stabbing line has a vertex of g on its
 * closed right (g is not always strictly left) and some has a vertex of g on
 * its closed left (g is not always strictly right): moving between the two
 * lines inside the set must cross g. Each half is a stabbing test with that
 * vertex added to R, or to L. */
gboolean
_pl_stab_meets_polygon (const PlVec2 *L, guint nl, const PlVec2 *R, guint nr,
                        const PlVec2 *g, guint ng, PlVec2 *scratch)
{
  /* Hulls of L and R once; each vertex of g is then added to one of them. */
  PlVec2 *hl = scratch, *hr = hl + 2 * nl + 3, *h2 = hr + 2 * nr + 3;
  guint nhl = _pl_convex_hull (L, nl, hl);
  guint nhr = _pl_convex_hull (R, nr, hr);
  gboolean right = FALSE;
  for (guint j = 0; j < ng && !right; j++)
    {
      hr[nhr] = g[j];
      guint n2 = _pl_convex_hull (hr, nhr + 1, h2);
      right = _pl_stab_separable_hulls (hl, nhl, h2, n2, NULL);
    }
  if (!right)
    return FALSE;
  for (guint j = 0; j < ng; j++)
    {
      hl[nhl] = g[j];
      guint n2 = _pl_convex_hull (hl, nhl + 1, h2);
      if (_pl_stab_separable_hulls (h2, n2, hr, nhr, NULL))
        return TRUE;
    }
  return FALSE;
}
