/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-benchmark-door.c: the benchmark's door — half way through the tour a
 * door is closed as a click would close it, and the very next frame must
 * no longer show what only that door led to; opened again, the frame after
 * must show it again (pl-benchmark.h, step 4). */
#define G_LOG_DOMAIN "pl-benchmark"
#include "config.h"

#include "pl-benchmark-private.h"

/* The door is closed this far through the tour run. */
#define DOOR_AT 0.5

static PlGlView *view_of (PlBenchmark *self) { return pl_window_get_gl_view (self->window); }
static PlDocument *doc_of (PlBenchmark *self) { return pl_window_get_document (self->window); }

/* Among the open doors the last frame's DV traversal crossed, the one that
 * alone leads to the most cells: the cells entered only in the subtrees of
 * steps crossing it. Fills door->exclusive; -1 when no door qualifies. */
static gint
pick_door (PlBenchmark *self, PlScene *scene)
{
  BenchDoor *door = &self->door;
  guint n = pl_dv_trace_n_steps (self->trace);
  gint best = -1;
  guint best_count = 0;
  g_autofree gboolean *inside = g_new0 (gboolean, MAX (n, 1u));
  PlBitset in, out;
  pl_bitset_init (&in, scene->cells.n);
  pl_bitset_init (&out, scene->cells.n);
  for (guint k = 0; k < n; k++)
    {
      const PlDvStep *cand = pl_dv_trace_get_step (self->trace, k);
      if (cand->portal < 0)
        continue;
      gint opening = scene->portals.v[cand->portal].opening;
      if (opening < 0 || scene->openings.v[opening].kind != PL_OPENING_DOOR || !scene->openings.v[opening].open ||
          opening == best)
        continue;
      pl_bitset_reset (&in);
      pl_bitset_reset (&out);
      for (guint i = 0; i < n; i++)
        {
          const PlDvStep *s = pl_dv_trace_get_step (self->trace, i);
          gboolean crosses = s->portal >= 0 && scene->portals.v[s->portal].opening == opening;
          inside[i] = crosses || (s->parent >= 0 && inside[s->parent]);
          pl_bitset_set (inside[i] ? &in : &out, s->cell);
        }
      guint count = 0;
      for (guint c = pl_bitset_next_set (&in, 0); c < in.n_bits; c = pl_bitset_next_set (&in, c + 1))
        count += !pl_bitset_get (&out, c);
      if (count > best_count)
        {
          best = opening;
          best_count = count;
          pl_bitset_reset (&door->exclusive);
          for (guint c = pl_bitset_next_set (&in, 0); c < in.n_bits; c = pl_bitset_next_set (&in, c + 1))
            if (!pl_bitset_get (&out, c))
              pl_bitset_set (&door->exclusive, c);
        }
    }
  pl_bitset_clear (&in);
  pl_bitset_clear (&out);
  door->exclusive_cells = best_count;
  return best;
}

/* How many of the door's exclusive cells `set` visits. */
static guint
exclusive_visited (PlBenchmark *self, const PlVisibleSet *set)
{
  const PlBitset *x = &self->door.exclusive;
  guint n = 0;
  for (guint c = pl_bitset_next_set (x, 0); c < x->n_bits; c = pl_bitset_next_set (x, c + 1))
    n += pl_bitset_get (&set->cells, c);
  return n;
}

void
_pl_benchmark_door_step (PlBenchmark *self, const PlGlFrame *f, double run_fraction)
{
  BenchDoor *door = &self->door;
  PlGlView *view = view_of (self);
  PlScene *scene = pl_document_get_scene (doc_of (self));
  /* The view's set is this frame's only if no later frame was drawn yet. */
  const PlVisibleSet *set = f->serial == pl_gl_view_get_frame_count (view) ? pl_gl_view_get_visible_set (view) : NULL;
  if (set == NULL || scene == NULL)
    return;
  switch (door->stage)
    {
    case DOOR_LOOKING:
      {
        if (run_fraction < DOOR_AT)
          return;
        PlView v;
        pl_gl_view_get_view (view, &v);
        pl_bitset_clear (&door->exclusive);
        pl_bitset_init (&door->exclusive, scene->cells.n);
        pl_culler_run (pl_document_get_culler (doc_of (self)), PL_CULL_DV_OBJECT, &v, &self->scratch, self->trace);
        gint opening = pick_door (self, scene);
        if (opening < 0)
          return;   /* no door in sight that hides anything: try the next frame */
        door->opening = opening;
        door->tour_frame = f->tour_frame;
        door->cells_before = f->cull.cells_visited;
        door->objects_before = f->cull.objects_accepted;
        door->toggle_serial = f->serial;
        door->toggle_us = g_get_monotonic_time ();
        door->stage = DOOR_CLOSED;
        /* As a click on the door does. */
        gtk_widget_activate_action (GTK_WIDGET (self->window), "win.toggle-door", "u", (guint32) opening);
        break;
      }
    case DOOR_CLOSED:
      if (f->serial <= door->toggle_serial)
        return;
      door->frames_to_effect = f->serial - door->toggle_serial;
      door->latency_ms = (f->end_us - door->toggle_us) / 1e3;
      door->cells_after = f->cull.cells_visited;
      door->objects_after = f->cull.objects_accepted;
      door->effect_next_frame = door->frames_to_effect == 1 && exclusive_visited (self, set) == 0;
      /* Open it again the way Undo does, without Undo's message over the view. */
      door->toggle_serial = f->serial;
      door->stage = DOOR_REOPENED;
      pl_document_undo (doc_of (self));
      break;
    case DOOR_REOPENED:
      if (f->serial <= door->toggle_serial)
        return;
      door->cells_reopened = f->cull.cells_visited;
      door->objects_reopened = f->cull.objects_accepted;
      door->reopened_next_frame = f->serial == door->toggle_serial + 1 && exclusive_visited (self, set) > 0;
      door->measured = TRUE;
      door->stage = DOOR_DONE;
      break;
    case DOOR_DONE:
    default:
      break;
    }
}
