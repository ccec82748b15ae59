/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-edit-opening.c: semi-automatic cutting of doors and windows. */
#define G_LOG_DOMAIN "test-edit-opening"
#include "config.h"

#include <string.h>

#include "pl-edit-opening.h"
#include "pl-command.h"
#include "pl-model.h"
#include "edit-fixture.h"

static PlCommand *
plan_cut (PlScene *s, PlOpeningKind kind, double x, double y, PlOpeningCut *cut)
{
  PlOpeningSpec spec;
  GError *error = NULL;
  pl_opening_spec_init (&spec, kind);
  gboolean ok = pl_edit_opening_plan (s, 0, pl_vec2 (x, y), &spec, 0.2, cut, &error);
  g_assert_no_error (error);
  g_assert_true (ok);
  return pl_edit_opening_command (s, cut);
}

static gboolean
cell_has_portal (const PlScene *s, guint cell, guint portal)
{
  for (guint k = 0; k < s->cells.v[cell].portals.n; k++)
    if (s->cells.v[cell].portals.v[k] == portal)
      return TRUE;
  return FALSE;
}

/* A door from room B to the corridor through the wall that runs along both
 * rooms: the wall is split where B's boundary begins, the opening lands on
 * the piece B shares with the corridor, and a portal joins the two cells. */
static void
test_door_splits_wall (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  guint n_walls = s->walls.n, n_openings = s->openings.n, n_portals = s->portals.n;
  PlOpeningCut cut;
  g_autoptr (PlCommand) c = plan_cut (s, PL_OPENING_DOOR, 6.0, 4.03, &cut);
  g_assert_cmpuint (cut.wall, ==, 4);
  g_assert_cmpint (cut.cells[0], ==, 2);   /* left of (0,4)->(8,4): the corridor */
  g_assert_cmpint (cut.cells[1], ==, 1);
  g_assert_cmpfloat_with_epsilon (cut.span[0], 4.0, 1e-9);
  g_assert_cmpfloat_with_epsilon (cut.span[1], 8.0, 1e-9);

  PlChanges changes = { 0 };
  pl_command_do (c, s, &changes);
  g_assert_true (pl_changes_need_rebuild (&changes));
  pl_changes_clear (&changes);
  fixture_assert_valid (s);

  g_assert_cmpuint (s->walls.n, ==, n_walls + 1);
  g_assert_cmpuint (s->openings.n, ==, n_openings + 1);
  g_assert_cmpuint (s->portals.n, ==, n_portals + 1);
  const PlWall *w4 = &s->walls.v[4], *w6 = &s->walls.v[n_walls];
  g_assert_cmpfloat (w4->a.x, ==, 0.0);
  g_assert_cmpfloat (w4->b.x, ==, 4.0);
  g_assert_cmpfloat (w6->a.x, ==, 4.0);
  g_assert_cmpfloat (w6->b.x, ==, 8.0);
  g_assert_cmpfloat (w6->b.y, ==, 4.0);
  g_assert_cmpfloat (w6->thickness, ==, w4->thickness);

  /* The old door stays on the first piece, where it was. */
  g_assert_cmpuint (s->openings.v[0].wall, ==, 4);
  g_assert_cmpfloat (s->openings.v[0].offset, ==, 1.5);

  const PlOpening *o = &s->openings.v[n_openings];
  g_assert_cmpint (o->kind, ==, PL_OPENING_DOOR);
  g_assert_cmpuint (o->wall, ==, n_walls);
  g_assert_cmpfloat_with_epsilon (o->offset, 2.0 - 0.45, 1e-12);
  g_assert_cmpfloat (o->width, ==, 0.9);
  g_assert_true (o->open);

  const PlPortal *p = &s->portals.v[n_portals];
  g_assert_cmpint (p->kind, ==, PL_PORTAL_DOOR);
  g_assert_cmpint (p->opening, ==, (gint) n_openings);
  g_assert_cmpfloat_with_epsilon (p->a.x, 5.55, 1e-12);
  g_assert_cmpfloat_with_epsilon (p->b.x, 6.45, 1e-12);
  g_assert_true (cell_has_portal (s, 1, n_portals));
  g_assert_true (cell_has_portal (s, 2, n_portals));
  g_assert_true (pl_scene_portal_passable (s, n_portals));

  /* The rebuilt model has the new door's leaf. */
  g_autoptr (PlModel) m = pl_model_build (s);
  g_assert_cmpuint (m->n_openings, ==, s->openings.n);
  g_assert_cmpuint (m->door_tris[n_openings].count, >, 0);

  g_autofree char *after = fixture_bytes (s);
  pl_command_undo (c, s, NULL);
  fixture_assert_valid (s);
  g_assert_cmpuint (s->walls.n, ==, n_walls);
  g_assert_cmpuint (s->portals.n, ==, n_portals);
  g_assert_false (cell_has_portal (s, 1, n_portals));
}

/* A window in an outside wall: one cell only, so no portal. */
static void
test_window_outside (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  guint n_portals = s->portals.n;
  PlOpeningCut cut;
  g_autoptr (PlCommand) c = plan_cut (s, PL_OPENING_WINDOW, 0.05, 2.0, &cut);
  g_assert_cmpuint (cut.wall, ==, 3);
  g_assert_true (cut.cells[0] == 0 || cut.cells[1] == 0);
  g_assert_true (cut.cells[0] == -1 || cut.cells[1] == -1);
  PlOpeningResult r;
  pl_edit_opening_build (s, &cut, &r);
  g_assert_cmpint (r.portal, ==, -1);
  /* Room A covers y in [0, 4] of the wall (0,6)->(0,0): split at y = 4 only. */
  g_assert_cmpuint (r.n_split, ==, 1);
  pl_opening_result_clear (&r);

  pl_command_do (c, s, NULL);
  fixture_assert_valid (s);
  g_assert_cmpuint (s->portals.n, ==, n_portals);
  const PlOpening *o = &s->openings.v[s->openings.n - 1];
  g_assert_cmpint (o->kind, ==, PL_OPENING_WINDOW);
  g_assert_cmpfloat (o->sill, ==, 0.9);
  g_assert_cmpfloat (o->head, ==, 2.1);
  g_assert_cmpfloat (o->width, ==, 1.2);
}

/* A click beside an existing door: the new one slides clear of it. */
static void
test_slides_past_door (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlOpeningCut cut;
  g_autoptr (PlCommand) c = plan_cut (s, PL_OPENING_DOOR, 1.9, 3.98, &cut);
  /* Door 0 covers [1.5, 2.4]; the nearer free place keeps a jamb before it. */
  g_assert_cmpfloat_with_epsilon (cut.opening.offset, 1.5 - PL_OPENING_JAMB - 0.9, 1e-12);
  pl_command_do (c, s, NULL);
  fixture_assert_valid (s);
  const PlOpening *o = &s->openings.v[s->openings.n - 1];
  g_assert_cmpuint (o->wall, ==, s->openings.v[0].wall);
  g_assert_cmpfloat (o->offset + o->width + PL_OPENING_JAMB, <=, s->openings.v[0].offset + 1e-12);
  /* The portal joins A and the corridor. */
  const PlPortal *p = &s->portals.v[s->portals.n - 1];
  g_assert_true ((p->cell[0] == 0 && p->cell[1] == 2) || (p->cell[0] == 2 && p->cell[1] == 0));
}

typedef struct {
  const char *name;
  double x, y;
  double wall_height;   /* > 0: lower wall 5 to this first */
  gint code;
} FailCase;

static const FailCase fail_cases[] = {
  { "no-wall", 2.0, 2.0, 0, PL_EDIT_OPENING_ERROR_NO_WALL },
  { "outside-building", 12.0, 2.0, 0, PL_EDIT_OPENING_ERROR_NO_WALL },
  { "too-low", 4.0, 3.2, 0.3, PL_EDIT_OPENING_ERROR_TOO_LOW },
};

static void
test_fail (gconstpointer data)
{
  const FailCase *fc = data;
  g_autoptr (PlScene) s = fixture_scene_new ();
  if (fc->wall_height > 0)
    s->walls.v[5].height = fc->wall_height;
  PlOpeningSpec spec;
  PlOpeningCut cut;
  GError *error = NULL;
  pl_opening_spec_init (&spec, PL_OPENING_DOOR);
  g_assert_false (pl_edit_opening_plan (s, 0, pl_vec2 (fc->x, fc->y), &spec, 0.2, &cut, &error));
  g_assert_error (error, PL_EDIT_OPENING_ERROR, fc->code);
  g_error_free (error);
}

/* Filling wall 5 until nothing more fits, then one more is refused. */
static void
test_full_wall (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlOpeningCut cut;
  g_autoptr (PlCommand) c1 = plan_cut (s, PL_OPENING_DOOR, 4.0, 0.5, &cut);
  g_assert_cmpfloat_with_epsilon (cut.opening.offset, PL_OPENING_JAMB, 1e-12);
  pl_command_do (c1, s, NULL);
  g_autoptr (PlCommand) c2 = plan_cut (s, PL_OPENING_DOOR, 4.0, 3.3, &cut);
  pl_command_do (c2, s, NULL);
  fixture_assert_valid (s);

  PlOpeningSpec spec;
  GError *error = NULL;
  pl_opening_spec_init (&spec, PL_OPENING_DOOR);
  g_assert_false (pl_edit_opening_plan (s, 0, pl_vec2 (4.0, 1.2), &spec, 0.2, &cut, &error));
  g_assert_error (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_NO_ROOM);
  g_error_free (error);
}

/* A wider request than the shared part allows shrinks to fit between jambs. */
static void
test_shrinks (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlOpeningSpec spec;
  PlOpeningCut cut;
  pl_opening_spec_init (&spec, PL_OPENING_WINDOW);
  spec.width = 10;
  g_assert_true (pl_edit_opening_plan (s, 0, pl_vec2 (8.0, 5.0), &spec, 0.2, &cut, NULL));
  /* The corridor's share of the east wall is [4, 6] of (8,0)->(8,6). */
  g_assert_cmpfloat_with_epsilon (cut.opening.width, 2.0 - 2 * PL_OPENING_JAMB, 1e-12);
  g_assert_cmpfloat_with_epsilon (cut.opening.offset, 4.0 + PL_OPENING_JAMB, 1e-12);
  g_autoptr (PlCommand) c = pl_edit_opening_command (s, &cut);
  pl_command_do (c, s, NULL);
  fixture_assert_valid (s);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/edit-opening/door-splits-wall", test_door_splits_wall);
  g_test_add_func ("/edit-opening/window-outside", test_window_outside);
  g_test_add_func ("/edit-opening/slides-past-door", test_slides_past_door);
  g_test_add_func ("/edit-opening/full-wall", test_full_wall);
  g_test_add_func ("/edit-opening/shrinks", test_shrinks);
  for (guint i = 0; i < G_N_ELEMENTS (fail_cases); i++)
    {
      g_autofree char *path = g_strdup_printf ("/edit-opening/fail/%s", fail_cases[i].name);
      g_test_add_data_func (path, &fail_cases[i], test_fail);
    }
  return g_test_run ();
}
