/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-undo-stack.c: the undo stack of pl-command.h. */
#define G_LOG_DOMAIN "pl-command"
#include "config.h"

#include <string.h>

#include "pl-command-private.h"

struct _PlUndoStack {
  PL_ARRAY (PlCommand *) steps;
  guint n_done;     /* steps[0..n_done) are done; the rest can be redone */
  gint  clean;      /* n_done of the saved state, or -1 when it cannot come back */
  guint limit;
};

PlUndoStack *
pl_undo_stack_new (guint limit)
{
  PlUndoStack *s = g_new0 (PlUndoStack, 1);
  s->limit = limit;
  return s;
}

void
pl_undo_stack_clear (PlUndoStack *s)
{
  for (guint i = 0; i < s->steps.n; i++)
    pl_command_free (s->steps.v[i]);
  s->steps.n = 0;
  s->n_done = 0;
  s->clean = 0;
}

void
pl_undo_stack_free (PlUndoStack *s)
{
  if (s == NULL)
    return;
  pl_undo_stack_clear (s);
  PL_ARRAY_CLEAR (s->steps);
  g_free (s);
}

/* Two pose commands merge when they move the same objects in the same order. */
static gboolean
can_merge (const PlCommand *top, const PlCommand *c)
{
  if (c->merge_key == 0 || top->merge_key != c->merge_key || top->kind != c->kind ||
      top->op != PL_OP_POSES || c->op != PL_OP_POSES || top->u.poses.after.n != c->u.poses.after.n)
    return FALSE;
  for (guint i = 0; i < c->u.poses.after.n; i++)
    if (top->u.poses.after.v[i].object != c->u.poses.after.v[i].object)
      return FALSE;
  return TRUE;
}

void
pl_undo_stack_push (PlUndoStack *s, PlScene *scene, PlCommand *c, PlChanges *changes)
{
  pl_command_do (c, scene, changes);

  for (guint i = s->n_done; i < s->steps.n; i++)
    pl_command_free (s->steps.v[i]);
  s->steps.n = s->n_done;
  if (s->clean > (gint) s->n_done)
    s->clean = -1;

  /* Merging into a step that is the saved state would lose that state. */
  if (s->n_done > 0 && s->clean != (gint) s->n_done && can_merge (s->steps.v[s->n_done - 1], c))
    {
      PlCommand *top = s->steps.v[s->n_done - 1];
      PlPoseArray tmp = top->u.poses.after;
      top->u.poses.after = c->u.poses.after;
      c->u.poses.after = tmp;
      pl_command_free (c);
      return;
    }

  PL_ARRAY_APPEND (s->steps, c);
  s->n_done++;
  if (s->limit > 0 && s->steps.n > s->limit)
    {
      pl_command_free (s->steps.v[0]);
      memmove (&s->steps.v[0], &s->steps.v[1], (s->steps.n - 1) * sizeof (PlCommand *));
      s->steps.n--;
      s->n_done--;
      s->clean = s->clean > 0 ? s->clean - 1 : -1;
    }
}

gboolean
pl_undo_stack_undo (PlUndoStack *s, PlScene *scene, PlChanges *changes)
{
  if (s->n_done == 0)
    return FALSE;
  s->n_done--;
  pl_command_undo (s->steps.v[s->n_done], scene, changes);
  return TRUE;
}

gboolean
pl_undo_stack_redo (PlUndoStack *s, PlScene *scene, PlChanges *changes)
{
  if (s->n_done >= s->steps.n)
    return FALSE;
  pl_command_do (s->steps.v[s->n_done], scene, changes);
  s->n_done++;
  return TRUE;
}

gboolean pl_undo_stack_can_undo (const PlUndoStack *s) { return s->n_done > 0; }
gboolean pl_undo_stack_can_redo (const PlUndoStack *s) { return s->n_done < s->steps.n; }
guint pl_undo_stack_depth (const PlUndoStack *s) { return s->n_done; }

const PlCommand *
pl_undo_stack_peek_undo (const PlUndoStack *s)
{
  return s->n_done > 0 ? s->steps.v[s->n_done - 1] : NULL;
}

const PlCommand *
pl_undo_stack_peek_redo (const PlUndoStack *s)
{
  return s->n_done < s->steps.n ? s->steps.v[s->n_done] : NULL;
}

void
pl_undo_stack_mark_clean (PlUndoStack *s)
{
  s->clean = (gint) s->n_done;
}

gboolean
pl_undo_stack_is_clean (const PlUndoStack *s)
{
  return s->clean == (gint) s->n_done;
}
