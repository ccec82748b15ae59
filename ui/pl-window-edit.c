/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-window-edit.c: the editing actions. Each turns its parameters into a
 * command (through gravity placement where furniture moves) and runs it
 * through the document; what cannot be done is said in a message. */
#define G_LOG_DOMAIN "pl-window"
#include "config.h"

#include <math.h>
#include <glib/gi18n.h>

#include "pl-window-private.h"
#include "pl-catalog.h"
#include "pl-placement.h"
#include "pl-edit-opening.h"
#include "pl-walk.h"

/* One press of R turns furniture by 15 degrees. */
#define TURN_STEP (G_PI / 12)
/* How far in front of the viewer a new piece is put down, metres. */
#define ADD_DISTANCE 1.5
/* How near a wall a click must be to cut it, metres. */
#define WALL_PICK 0.3

static PlScene *
scene_of (PlWindow *self)
{
  return pl_document_get_scene (self->doc);
}

static gboolean
check_object (PlWindow *self, guint object)
{
  PlScene *scene = scene_of (self);
  if (scene != NULL && object < scene->objects.n)
    return TRUE;
  _pl_window_show_message (self, _("There is no such object."));
  return FALSE;
}

/* The placement's refusal, in words: `outside` when the place is not in the
 * building, `no_room` when something is in the way. */
static void
placement_failed (PlWindow *self, const GError *error, const char *outside, const char *no_room)
{
  gboolean out = g_error_matches (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_OUTSIDE);
  _pl_window_show_message (self, out ? outside : no_room);
  g_debug ("%s", error->message);
}

static void
execute_poses (PlWindow *self, PlCommandKind kind, PlPoseArray *poses)
{
  g_autoptr (GError) error = NULL;
  PlCommand *c = pl_command_new_set_poses (scene_of (self), kind, poses->v, poses->n, &error);
  if (c != NULL)
    pl_document_execute (self->doc, c);
}

static void
toggle_door_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  PlScene *scene = scene_of (self);
  guint opening = g_variant_get_uint32 (param);
  if (scene == NULL || opening >= scene->openings.n || scene->openings.v[opening].kind != PL_OPENING_DOOR)
    {
      _pl_window_show_message (self, _("There is no such door."));
      return;
    }
  PlCommand *c = pl_command_new_set_door (scene, opening, !scene->openings.v[opening].open, NULL);
  if (c != NULL)
    pl_document_execute (self->doc, c);
}

static void
move_object_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  guint object;
  double x, y;
  g_variant_get (param, "(udd)", &object, &x, &y);
  if (!check_object (self, object))
    return;
  PlPoseArray poses = { 0 };
  g_autoptr (GError) error = NULL;
  if (pl_placement_move (scene_of (self), object, pl_vec2 (x, y), &poses, &error))
    execute_poses (self, PL_COMMAND_MOVE, &poses);
  else
    placement_failed (self, error, _("Cannot move it there: that place is outside the building."),
                      _("Cannot move it there: there is no room for it."));
  PL_ARRAY_CLEAR (poses);
}

static void
rotate (PlWindow *self, guint object, double delta)
{
  if (!check_object (self, object))
    return;
  PlPoseArray poses = { 0 };
  g_autoptr (GError) error = NULL;
  if (pl_placement_rotate (scene_of (self), object, delta, &poses, &error))
    execute_poses (self, PL_COMMAND_ROTATE, &poses);
  else
    placement_failed (self, error, _("Cannot turn it: there is no room for it to turn."),
                      _("Cannot turn it: there is no room for it to turn."));
  PL_ARRAY_CLEAR (poses);
}

static void
rotate_object_action (GtkWidget *widget, const char *name, GVariant *param)
{
  guint object;
  double delta;
  g_variant_get (param, "(ud)", &object, &delta);
  rotate (PL_WINDOW (widget), object, delta);
}

static void
rotate_selected_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  gint selected = pl_document_get_selected (self->doc);
  if (selected < 0)
    {
      _pl_window_show_message (self, _("Select a piece of furniture first: click it."));
      return;
    }
  rotate (self, (guint) selected, g_variant_get_double (param));
}

static void
add_at (PlWindow *self, const char *type_name, PlVec2 where)
{
  PlScene *scene = scene_of (self);
  guint type;
  if (scene == NULL || !pl_catalog_lookup (scene->catalog, type_name, &type))
    {
      _pl_window_show_message (self, _("There is no such piece of furniture."));
      return;
    }
  PlView view;
  pl_gl_view_get_view (self->gl_view, &view);
  /* Face the viewer: the catalog's front is +y. */
  PlPlacementPiece piece = { type, view.storey, where, view.yaw + G_PI / 2, pl_vec3 (1, 1, 1) };
  piece.yaw = remainder (piece.yaw, 2 * G_PI);
  double z;
  g_autoptr (GError) error = NULL;
  if (!pl_placement_find_free (scene, &piece, &z, &error))
    {
      placement_failed (self, error, _("Cannot add it there: that place is outside the building."),
                        _("Cannot add it there: there is no room for it."));
      return;
    }
  PlCommand *c = pl_command_new_add_object (scene, type, piece.storey, pl_vec3 (piece.center.x, piece.center.y, z),
                                            piece.yaw, piece.scale, &error);
  if (c != NULL)
    pl_document_execute (self->doc, c);
}

static void
add_object_action (GtkWidget *widget, const char *name, GVariant *param)
{
  const char *type;
  double x, y;
  g_variant_get (param, "(&sdd)", &type, &x, &y);
  add_at (PL_WINDOW (widget), type, pl_vec2 (x, y));
}

static void
add_in_front_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  PlView view;
  pl_gl_view_get_view (self->gl_view, &view);
  PlVec2 where = pl_vec2 (view.eye.x + ADD_DISTANCE * cos (view.yaw), view.eye.y + ADD_DISTANCE * sin (view.yaw));
  add_at (self, g_variant_get_string (param, NULL), where);
}

static void
delete_object (PlWindow *self, guint object)
{
  if (!check_object (self, object))
    return;
  PlScene *scene = scene_of (self);
  /* What rests on the piece falls first, in the same undo step. */
  PlPoseArray fall = { 0 };
  pl_placement_fall (scene, object, &fall);
  PlCommand *del = pl_command_new_delete_object (scene, object, NULL);
  PlCommand *c = del;
  if (fall.n > 0)
    {
      PlCommand *parts[2] = { pl_command_new_set_poses (scene, PL_COMMAND_MOVE, fall.v, fall.n, NULL), del };
      c = parts[0] ? pl_command_new_group (PL_COMMAND_DELETE, parts, 2) : del;
    }
  PL_ARRAY_CLEAR (fall);
  pl_document_execute (self->doc, c);
}

static void
delete_object_action (GtkWidget *widget, const char *name, GVariant *param)
{
  delete_object (PL_WINDOW (widget), g_variant_get_uint32 (param));
}

static void
delete_selected_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  gint selected = pl_document_get_selected (self->doc);
  if (selected < 0)
    {
      _pl_window_show_message (self, _("Select a piece of furniture first: click it."));
      return;
    }
  delete_object (self, (guint) selected);
}

static void
cut_opening_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  PlScene *scene = scene_of (self);
  const char *kind;
  guint storey;
  double x, y;
  g_variant_get (param, "(&sudd)", &kind, &storey, &x, &y);
  if (scene == NULL)
    return;
  PlOpeningSpec spec;
  pl_opening_spec_init (&spec, g_strcmp0 (kind, "window") == 0 ? PL_OPENING_WINDOW : PL_OPENING_DOOR);
  PlOpeningCut cut;
  g_autoptr (GError) error = NULL;
  if (!pl_edit_opening_plan (scene, storey, pl_vec2 (x, y), &spec, WALL_PICK, &cut, &error))
    {
      const char *why;
      if (g_error_matches (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_NO_WALL))
        why = _("Click on a wall to cut an opening into it.");
      else if (g_error_matches (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_TOO_LOW))
        why = _("This wall is too low for the opening.");
      else if (g_error_matches (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_NO_ROOM))
        why = _("There is no room left in this wall for the opening.");
      else
        why = _("This wall has no room on either side to open onto.");
      _pl_window_show_message (self, why);
      g_debug ("%s", error->message);
      return;
    }
  pl_document_execute (self->doc, pl_edit_opening_command (scene, &cut));
}

void
_pl_window_class_init_edit (GtkWidgetClass *widget_class)
{
  gtk_widget_class_install_action (widget_class, "win.toggle-door", "u", toggle_door_action);
  gtk_widget_class_install_action (widget_class, "win.move-object", "(udd)", move_object_action);
  gtk_widget_class_install_action (widget_class, "win.rotate-object", "(ud)", rotate_object_action);
  gtk_widget_class_install_action (widget_class, "win.rotate-selected", "d", rotate_selected_action);
  gtk_widget_class_install_action (widget_class, "win.add-object", "(sdd)", add_object_action);
  gtk_widget_class_install_action (widget_class, "win.add-in-front", "s", add_in_front_action);
  gtk_widget_class_install_action (widget_class, "win.delete-object", "u", delete_object_action);
  gtk_widget_class_install_action (widget_class, "win.delete-selected", NULL, delete_selected_action);
  gtk_widget_class_install_action (widget_class, "win.cut-opening", "(sudd)", cut_opening_action);

  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_r, 0, "win.rotate-selected", "d", TURN_STEP);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_R, GDK_SHIFT_MASK, "win.rotate-selected", "d", -TURN_STEP);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_r, GDK_SHIFT_MASK, "win.rotate-selected", "d", -TURN_STEP);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_Delete, 0, "win.delete-selected", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_KP_Delete, 0, "win.delete-selected", NULL);
}
