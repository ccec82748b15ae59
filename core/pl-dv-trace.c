/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-dv"
#include "config.h"

#include "pl-cull-private.h"

struct _PlDvTrace {
  PlCullMethod method;
  PlWedge      view_wedge;
  PL_ARRAY (PlDvStep) steps;
  PL_ARRAY (guint)    objects;
};

PlDvTrace *
pl_dv_trace_new (void)
{
  PlDvTrace *t = g_new0 (PlDvTrace, 1);
  pl_dv_trace_reset (t);
  return t;
}

void
pl_dv_trace_free (PlDvTrace *t)
{
  if (t == NULL)
    return;
  PL_ARRAY_CLEAR (t->steps);
  PL_ARRAY_CLEAR (t->objects);
  g_free (t);
}

void
pl_dv_trace_reset (PlDvTrace *t)
{
  t->method = PL_CULL_NONE;
  pl_wedge_full (pl_vec2 (0, 0), &t->view_wedge);
  t->steps.n = 0;
  t->objects.n = 0;
}

PlCullMethod
pl_dv_trace_method (const PlDvTrace *t)
{
  return t->method;
}

const PlWedge *
pl_dv_trace_view_wedge (const PlDvTrace *t)
{
  return &t->view_wedge;
}

guint
pl_dv_trace_n_steps (const PlDvTrace *t)
{
  return t->steps.n;
}

const PlDvStep *
pl_dv_trace_get_step (const PlDvTrace *t, guint i)
{
  g_return_val_if_fail (i < t->steps.n, NULL);
  return &t->steps.v[i];
}

const guint *
pl_dv_trace_objects (const PlDvTrace *t)
{
  return t->objects.v;
}

guint
pl_dv_trace_portal_sequence (const PlDvTrace *t, guint step, guint *portals, guint max)
{
  g_return_val_if_fail (step < t->steps.n, 0);
  guint depth = t->steps.v[step].depth;
  for (gint s = (gint) step; s >= 0; s = t->steps.v[s].parent)
    {
      if (t->steps.v[s].portal < 0)
        continue;
      guint pos = t->steps.v[s].depth - 1;
      if (pos < max)
        portals[pos] = (guint) t->steps.v[s].portal;
    }
  return depth;
}

void
_pl_dv_trace_begin (PlDvTrace *t, PlCullMethod method, const PlWedge *view_wedge)
{
  pl_dv_trace_reset (t);
  t->method = method;
  t->view_wedge = *view_wedge;
}

guint
_pl_dv_trace_add_step (PlDvTrace *t, gint parent, guint depth, guint cell, gint portal,
                       gboolean through_wall, const PlWedge *wedge, gint covered_by)
{
  PlDvStep *s = PL_ARRAY_PUSH (t->steps);
  s->through_wall = through_wall;
  s->parent = parent;
  s->depth = depth;
  s->cell = cell;
  s->portal = portal;
  s->wedge = *wedge;
  s->covered_by = covered_by;
  s->accepted_first = s->rejected_first = t->objects.n;
  return t->steps.n - 1;
}

static void
append (PlDvTrace *t, const guint *v, guint n)
{
  for (guint i = 0; i < n; i++)
    PL_ARRAY_APPEND (t->objects, v[i]);
}

void
_pl_dv_trace_set_objects (PlDvTrace *t, guint step, const guint *whole, guint nw,
                          const guint *partial, guint np, const guint *rejected, guint nr)
{
  PlDvStep *s = &t->steps.v[step];
  s->accepted_first = t->objects.n;
  append (t, whole, nw);
  append (t, partial, np);
  s->n_accepted = nw + np;
  s->n_whole = nw;
  s->rejected_first = t->objects.n;
  append (t, rejected, nr);
  s->n_rejected = nr;
}
