/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-command.c: every undoable command restores the scene exactly, and the
 * undo stack keeps its promises (redo, clean state, merging, limit). */
#define G_LOG_DOMAIN "test-command"
#include "config.h"

#include <string.h>

#include "pl-command.h"
#include "pl-edit-opening.h"
#include "pl-placement.h"
#include "edit-fixture.h"

/* The derived fields the file does not hold: bounds, membership both ways,
 * cell portal lists. Equal when pl_scene_finish() would give the same. */
static void
assert_derived_equal (const PlScene *a, const PlScene *b)
{
  g_assert_cmpuint (a->cells.n, ==, b->cells.n);
  g_assert_cmpuint (a->objects.n, ==, b->objects.n);
  for (guint i = 0; i < a->cells.n; i++)
    {
      const PlCell *ca = &a->cells.v[i], *cb = &b->cells.v[i];
      g_assert_cmpmem (ca->objects.v, ca->objects.n * sizeof (guint), cb->objects.v, cb->objects.n * sizeof (guint));
      g_assert_cmpmem (ca->portals.v, ca->portals.n * sizeof (guint), cb->portals.v, cb->portals.n * sizeof (guint));
      g_assert_cmpint (ca->has_floor, ==, cb->has_floor);
    }
  for (guint i = 0; i < a->objects.n; i++)
    {
      const PlObject *oa = &a->objects.v[i], *ob = &b->objects.v[i];
      g_assert_cmpmem (&oa->box, sizeof oa->box, &ob->box, sizeof ob->box);
      g_assert_cmpmem (oa->footprint, sizeof oa->footprint, ob->footprint, sizeof ob->footprint);
      g_assert_cmpmem (oa->cells.v, oa->cells.n * sizeof (guint), ob->cells.v, ob->cells.n * sizeof (guint));
    }
}

/* Builders of one command each against the fixture. */
static PlCommand *
build_move (PlScene *s)
{
  PlObjectPose p = { 0, pl_vec3 (1.5, 2.5, 0), s->objects.v[0].yaw };
  return pl_command_new_set_poses (s, PL_COMMAND_MOVE, &p, 1, NULL);
}

static PlCommand *
build_move_across (PlScene *s)
{
  /* Desk B into room A: its cell membership changes. */
  PlObjectPose p = { 1, pl_vec3 (2, 3.2, 0), 0 };
  return pl_command_new_set_poses (s, PL_COMMAND_MOVE, &p, 1, NULL);
}

static PlCommand *
build_rotate (PlScene *s)
{
  PlObjectPose p = { 0, s->objects.v[0].position, 0.3 };
  return pl_command_new_set_poses (s, PL_COMMAND_ROTATE, &p, 1, NULL);
}

static PlCommand *
build_add (PlScene *s)
{
  return pl_command_new_add_object (s, 0, 0, pl_vec3 (6, 5, 0), 0.5, pl_vec3 (1, 1, 1), NULL);
}

static PlCommand *
build_delete_first (PlScene *s)
{
  /* The first object: every index above it shifts, in both directions. */
  return pl_command_new_delete_object (s, 0, NULL);
}

static PlCommand *
build_delete_last (PlScene *s)
{
  return pl_command_new_delete_object (s, s->objects.n - 1, NULL);
}

static PlCommand *
build_open_door (PlScene *s)
{
  return pl_command_new_set_door (s, 1, TRUE, NULL);
}

static PlCommand *
build_close_door (PlScene *s)
{
  return pl_command_new_set_door (s, 0, FALSE, NULL);
}

static PlCommand *
build_cut (PlScene *s)
{
  PlOpeningSpec spec;
  PlOpeningCut cut;
  pl_opening_spec_init (&spec, PL_OPENING_DOOR);
  g_assert_true (pl_edit_opening_plan (s, 0, pl_vec2 (6, 4.02), &spec, 0.2, &cut, NULL));
  return pl_edit_opening_command (s, &cut);
}

static PlCommand *
build_delete_with_fall (PlScene *s)
{
  /* What the application does to delete a desk: what rests on it falls first. */
  PlPoseArray fall = { 0 };
  pl_placement_fall (s, 0, &fall);
  g_assert_cmpuint (fall.n, ==, 1);
  PlCommand *parts[2] = {
    pl_command_new_set_poses (s, PL_COMMAND_MOVE, fall.v, fall.n, NULL),
    pl_command_new_delete_object (s, 0, NULL),
  };
  PL_ARRAY_CLEAR (fall);
  return pl_command_new_group (PL_COMMAND_DELETE, parts, 2);
}

typedef struct {
  const char    *name;
  PlCommand   *(*build) (PlScene *s);
  PlCommandKind  kind;
  PlChangeFlags  flags;
} CommandCase;

static const CommandCase command_cases[] = {
  { "move", build_move, PL_COMMAND_MOVE, PL_CHANGE_OBJECTS },
  { "move-across-cells", build_move_across, PL_COMMAND_MOVE, PL_CHANGE_OBJECTS },
  { "rotate", build_rotate, PL_COMMAND_ROTATE, PL_CHANGE_OBJECTS },
  { "add", build_add, PL_COMMAND_ADD, PL_CHANGE_STRUCTURE },
  { "delete-first", build_delete_first, PL_COMMAND_DELETE, PL_CHANGE_STRUCTURE },
  { "delete-last", build_delete_last, PL_COMMAND_DELETE, PL_CHANGE_STRUCTURE },
  { "open-door", build_open_door, PL_COMMAND_DOOR, PL_CHANGE_DOORS },
  { "close-door", build_close_door, PL_COMMAND_DOOR, PL_CHANGE_DOORS },
  { "cut-opening", build_cut, PL_COMMAND_CUT_OPENING, PL_CHANGE_TOPOLOGY },
  { "delete-with-fall", build_delete_with_fall, PL_COMMAND_DELETE, PL_CHANGE_STRUCTURE | PL_CHANGE_OBJECTS },
};

/* Do, undo, redo, undo through the stack: the bytes and the derived state
 * after undo equal the original ones, after redo the edited ones. */
static void
test_do_undo (gconstpointer data)
{
  const CommandCase *cc = data;
  g_autoptr (PlScene) s = fixture_scene_new ();
  g_autoptr (PlScene) original = pl_scene_copy (s);
  g_autoptr (PlUndoStack) stack = pl_undo_stack_new (0);
  PlChanges changes = { 0 };
  g_autofree char *before = fixture_bytes (s);

  PlCommand *c = cc->build (s);
  g_assert_nonnull (c);
  g_assert_cmpint (pl_command_get_kind (c), ==, cc->kind);
  pl_undo_stack_push (stack, s, c, &changes);
  g_assert_cmpint (changes.flags, ==, cc->flags);
  fixture_assert_valid (s);
  g_autofree char *after = fixture_bytes (s);
  g_assert_cmpstr (after, !=, before);
  g_autoptr (PlScene) edited = pl_scene_copy (s);

  guint64 rev = s->revision;
  g_assert_true (pl_undo_stack_undo (stack, s, &changes));
  g_assert_cmpint (changes.flags, ==, cc->flags);
  g_assert_cmpuint (s->revision, >, rev);
  g_autofree char *undone = fixture_bytes (s);
  g_assert_cmpstr (undone, ==, before);
  assert_derived_equal (s, original);

  g_assert_true (pl_undo_stack_redo (stack, s, NULL));
  g_autofree char *redone = fixture_bytes (s);
  g_assert_cmpstr (redone, ==, after);
  assert_derived_equal (s, edited);

  g_assert_true (pl_undo_stack_undo (stack, s, NULL));
  g_autofree char *again = fixture_bytes (s);
  g_assert_cmpstr (again, ==, before);
  assert_derived_equal (s, original);
  g_assert_false (pl_undo_stack_undo (stack, s, NULL));
  pl_changes_clear (&changes);
}

/* Several different commands in a row, then all undone: back to the start. */
static void
test_sequence (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  g_autoptr (PlScene) original = pl_scene_copy (s);
  g_autoptr (PlUndoStack) stack = pl_undo_stack_new (0);
  g_autofree char *before = fixture_bytes (s);

  /* An order in which every step still applies to what the earlier ones left. */
  static const guint order[] = { 9, 0, 2, 3, 6, 7, 8, 1, 5, 4 };
  for (guint i = 0; i < G_N_ELEMENTS (order); i++)
    {
      PlCommand *c = command_cases[order[i]].build (s);
      g_assert_nonnull (c);
      pl_undo_stack_push (stack, s, c, NULL);
      fixture_assert_valid (s);
    }
  g_assert_cmpuint (pl_undo_stack_depth (stack), ==, G_N_ELEMENTS (order));
  while (pl_undo_stack_undo (stack, s, NULL))
    ;
  g_autofree char *undone = fixture_bytes (s);
  g_assert_cmpstr (undone, ==, before);
  assert_derived_equal (s, original);
}

static void
test_changes_lists (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlChanges changes = { 0 };
  PlObjectPose poses[2] = {
    { 2, s->objects.v[2].position, 1.0 },
    { 0, pl_vec3 (1.8, 1.5, 0), 0 },
  };
  PlCommand *c = pl_command_new_set_poses (s, PL_COMMAND_MOVE, poses, 2, NULL);
  pl_command_do (c, s, &changes);
  g_assert_cmpint (changes.flags, ==, PL_CHANGE_OBJECTS);
  g_assert_cmpuint (changes.objects.n, ==, 2);
  g_assert_cmpuint (changes.objects.v[0], ==, 0);
  g_assert_cmpuint (changes.objects.v[1], ==, 2);
  g_assert_false (pl_changes_need_rebuild (&changes));
  g_assert_cmpint (pl_command_get_subject (c), ==, 2);
  pl_command_undo (c, s, &changes);
  g_assert_cmpuint (changes.objects.n, ==, 2);
  pl_command_free (c);

  c = pl_command_new_set_door (s, 1, TRUE, NULL);
  pl_command_do (c, s, &changes);
  g_assert_cmpint (changes.flags, ==, PL_CHANGE_DOORS);
  g_assert_cmpuint (changes.openings.n, ==, 1);
  g_assert_cmpuint (changes.openings.v[0], ==, 1);
  g_assert_cmpuint (changes.objects.n, ==, 0);
  pl_command_free (c);

  c = build_add (s);
  pl_command_do (c, s, &changes);
  g_assert_true (pl_changes_need_rebuild (&changes));
  g_assert_cmpint (pl_command_get_subject (c), ==, (gint) s->objects.n - 1);
  pl_command_free (c);
  pl_changes_clear (&changes);
}

typedef struct {
  const char *name;
  PlCommand *(*build) (PlScene *s, GError **error);
  gint code;
} ErrorCase;

static PlCommand *err_pose_index (PlScene *s, GError **e)
{
  PlObjectPose p = { 99, pl_vec3 (1, 1, 0), 0 };
  return pl_command_new_set_poses (s, PL_COMMAND_MOVE, &p, 1, e);
}
static PlCommand *err_pose_twice (PlScene *s, GError **e)
{
  PlObjectPose p[2] = { { 0, pl_vec3 (1, 1, 0), 0 }, { 0, pl_vec3 (1, 2, 0), 0 } };
  return pl_command_new_set_poses (s, PL_COMMAND_MOVE, p, 2, e);
}
static PlCommand *err_pose_same (PlScene *s, GError **e)
{
  PlObjectPose p = { 1, s->objects.v[1].position, s->objects.v[1].yaw };
  return pl_command_new_set_poses (s, PL_COMMAND_MOVE, &p, 1, e);
}
static PlCommand *err_delete (PlScene *s, GError **e) { return pl_command_new_delete_object (s, s->objects.n, e); }
static PlCommand *err_door_index (PlScene *s, GError **e) { return pl_command_new_set_door (s, 7, TRUE, e); }
static PlCommand *err_door_same (PlScene *s, GError **e) { return pl_command_new_set_door (s, 0, TRUE, e); }
static PlCommand *err_add_type (PlScene *s, GError **e)
{
  return pl_command_new_add_object (s, 10000, 0, pl_vec3 (1, 1, 0), 0, pl_vec3 (1, 1, 1), e);
}
static PlCommand *err_window (PlScene *s, GError **e)
{
  PlOpening w = { PL_OPENING_WINDOW, 0, 5, 1, 0.9, 2, FALSE, PL_HINGE_START, 1 };
  guint o = pl_scene_add_opening (s, &w);
  return pl_command_new_set_door (s, o, TRUE, e);
}

static const ErrorCase error_cases[] = {
  { "pose-index", err_pose_index, PL_COMMAND_ERROR_INDEX },
  { "pose-twice", err_pose_twice, PL_COMMAND_ERROR_INDEX },
  { "pose-same", err_pose_same, PL_COMMAND_ERROR_NO_CHANGE },
  { "delete-index", err_delete, PL_COMMAND_ERROR_INDEX },
  { "door-index", err_door_index, PL_COMMAND_ERROR_INDEX },
  { "door-same", err_door_same, PL_COMMAND_ERROR_NO_CHANGE },
  { "add-type", err_add_type, PL_COMMAND_ERROR_INDEX },
  { "window", err_window, PL_COMMAND_ERROR_KIND },
};

static void
test_errors (gconstpointer data)
{
  const ErrorCase *ec = data;
  g_autoptr (PlScene) s = fixture_scene_new ();
  GError *error = NULL;
  PlCommand *c = ec->build (s, &error);
  g_assert_null (c);
  g_assert_error (error, PL_COMMAND_ERROR, ec->code);
  g_error_free (error);
}

static PlCommand *
drag_step (PlScene *s, double x, guint key)
{
  PlObjectPose p = { 0, pl_vec3 (x, 1.5, 0), 0 };
  PlCommand *c = pl_command_new_set_poses (s, PL_COMMAND_MOVE, &p, 1, NULL);
  pl_command_set_merge_key (c, key);
  return c;
}

static void
test_merge (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  g_autoptr (PlUndoStack) stack = pl_undo_stack_new (0);
  g_autofree char *before = fixture_bytes (s);

  pl_undo_stack_push (stack, s, drag_step (s, 2.1, 7), NULL);
  pl_undo_stack_push (stack, s, drag_step (s, 2.2, 7), NULL);
  pl_undo_stack_push (stack, s, drag_step (s, 2.3, 7), NULL);
  g_assert_cmpuint (pl_undo_stack_depth (stack), ==, 1);
  g_assert_cmpfloat (s->objects.v[0].position.x, ==, 2.3);
  /* A new gesture is a new step. */
  pl_undo_stack_push (stack, s, drag_step (s, 2.4, 8), NULL);
  g_assert_cmpuint (pl_undo_stack_depth (stack), ==, 2);
  g_assert_true (pl_undo_stack_undo (stack, s, NULL));
  g_assert_cmpfloat (s->objects.v[0].position.x, ==, 2.3);
  g_assert_true (pl_undo_stack_undo (stack, s, NULL));
  g_autofree char *undone = fixture_bytes (s);
  g_assert_cmpstr (undone, ==, before);
}

static void
test_clean (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  g_autoptr (PlUndoStack) stack = pl_undo_stack_new (0);
  g_assert_true (pl_undo_stack_is_clean (stack));
  pl_undo_stack_push (stack, s, build_open_door (s), NULL);
  g_assert_false (pl_undo_stack_is_clean (stack));
  pl_undo_stack_mark_clean (stack);
  g_assert_true (pl_undo_stack_is_clean (stack));
  /* Merging never swallows the saved step. */
  pl_undo_stack_push (stack, s, drag_step (s, 2.1, 3), NULL);
  pl_undo_stack_push (stack, s, drag_step (s, 2.2, 3), NULL);
  g_assert_cmpuint (pl_undo_stack_depth (stack), ==, 2);
  g_assert_false (pl_undo_stack_is_clean (stack));
  g_assert_true (pl_undo_stack_undo (stack, s, NULL));
  g_assert_true (pl_undo_stack_is_clean (stack));
  g_assert_true (pl_undo_stack_undo (stack, s, NULL));
  g_assert_false (pl_undo_stack_is_clean (stack));
  /* A new branch from before the saved state: it can never come back. */
  pl_undo_stack_push (stack, s, build_close_door (s), NULL);
  g_assert_false (pl_undo_stack_can_redo (stack));
  g_assert_true (pl_undo_stack_undo (stack, s, NULL));
  g_assert_false (pl_undo_stack_is_clean (stack));
  pl_undo_stack_clear (stack);
  g_assert_true (pl_undo_stack_is_clean (stack));
  g_assert_false (pl_undo_stack_can_undo (stack));
}

static void
test_limit (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  g_autoptr (PlUndoStack) stack = pl_undo_stack_new (2);
  pl_undo_stack_push (stack, s, drag_step (s, 2.1, 0), NULL);
  pl_undo_stack_push (stack, s, drag_step (s, 2.2, 0), NULL);
  pl_undo_stack_push (stack, s, drag_step (s, 2.3, 0), NULL);
  g_assert_cmpuint (pl_undo_stack_depth (stack), ==, 2);
  g_assert_true (pl_undo_stack_undo (stack, s, NULL));
  g_assert_true (pl_undo_stack_undo (stack, s, NULL));
  g_assert_false (pl_undo_stack_undo (stack, s, NULL));
  /* The oldest step is gone: the first move stays. */
  g_assert_cmpfloat (s->objects.v[0].position.x, ==, 2.1);
  g_assert_nonnull (pl_undo_stack_peek_redo (stack));
  g_assert_null (pl_undo_stack_peek_undo (stack));
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  for (guint i = 0; i < G_N_ELEMENTS (command_cases); i++)
    {
      g_autofree char *path = g_strdup_printf ("/command/do-undo/%s", command_cases[i].name);
      g_test_add_data_func (path, &command_cases[i], test_do_undo);
    }
  for (guint i = 0; i < G_N_ELEMENTS (error_cases); i++)
    {
      g_autofree char *path = g_strdup_printf ("/command/error/%s", error_cases[i].name);
      g_test_add_data_func (path, &error_cases[i], test_errors);
    }
  g_test_add_func ("/command/sequence", test_sequence);
  g_test_add_func ("/command/changes", test_changes_lists);
  g_test_add_func ("/command/stack/merge", test_merge);
  g_test_add_func ("/command/stack/clean", test_clean);
  g_test_add_func ("/command/stack/limit", test_limit);
  return g_test_run ();
}
