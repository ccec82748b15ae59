/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-view-input.c: the plan view's pointer and keys — pan, zoom,
 * select and drag furniture, open and close doors, cut openings. Edits go
 * through the document (furniture drags, with gravity and collision from
 * pl-placement.h) or through the window's actions (doors, openings). */
#define G_LOG_DOMAIN "pl-plan-view"
#include "config.h"

#include <math.h>

#include "pl-plan-view-private.h"
#include "pl-placement.h"

/* Pixels a press may move before it becomes a drag. */
#define DRAG_SLOP 4.0
/* How near a door a click must be, pixels. */
#define DOOR_PICK_PX 6.0
/* Keyboard pan step, pixels; zoom step per wheel notch. */
#define KEY_PAN 48.0
#define WHEEL_ZOOM 1.15

static PlVec2
to_world (PlPlanView *self, double x, double y)
{
  return pl_plan_transform_to_world (pl_plan_view_get_transform (self), pl_vec2 (x, y));
}

static gboolean
select_tool (PlPlanView *self)
{
  return g_strcmp0 (self->tool, "select") == 0;
}

/* ---- dragging furniture ---- */

/* Moves the dragged piece towards the pointer: placement finds where it can
 * rest (on the floor or on what is under it, clear of walls and other
 * pieces) and the move joins the drag's single undo step. */
static void
drag_object_to (PlPlanView *self, PlVec2 pointer)
{
  PlScene *scene = _pl_plan_view_scene (self);
  if (scene == NULL || self->drag_object < 0 || (guint) self->drag_object >= scene->objects.n)
    return;
  PlVec2 target = pl_vec2_add (pointer, self->grab_offset);
  PlPoseArray poses = { 0 };
  g_autoptr (GError) error = NULL;
  if (pl_placement_move (scene, (guint) self->drag_object, target, &poses, &error))
    {
      PlCommand *c = pl_command_new_set_poses (scene, PL_COMMAND_MOVE, poses.v, poses.n, NULL);
      if (c != NULL)
        {
          pl_command_set_merge_key (c, self->merge_serial);
          pl_document_execute (self->doc, c);
        }
    }
  else
    g_debug ("cannot move object %d there: %s", self->drag_object, error->message);
  PL_ARRAY_CLEAR (poses);
}

/* ---- primary button: select, drag, doors, openings, pan ---- */

static void
on_primary_begin (GtkGestureDrag *gesture, double x, double y, gpointer data)
{
  PlPlanView *self = data;
  PlScene *scene = _pl_plan_view_scene (self);
  gtk_widget_grab_focus (GTK_WIDGET (self));
  self->drag_mode = PLAN_DRAG_CLICK;
  self->drag_start = *pl_plan_view_get_transform (self);
  self->drag_object = -1;
  self->press_door = -1;
  self->press_world = to_world (self, x, y);
  if (scene == NULL)
    return;
  GdkModifierType mods = gtk_event_controller_get_current_event_state (GTK_EVENT_CONTROLLER (gesture));
  if (mods & GDK_CONTROL_MASK)
    {
      self->drag_mode = PLAN_DRAG_PAN;
      return;
    }
  if (!select_tool (self))
    return;
  gint object = pl_plan_pick_object (scene, self->storey, self->press_world);
  if (object >= 0)
    {
      pl_document_set_selected (self->doc, object);
      self->drag_mode = PLAN_DRAG_OBJECT;
      self->drag_object = object;
      const PlObject *o = &scene->objects.v[object];
      self->grab_offset = pl_vec2_sub (pl_vec2 (o->position.x, o->position.y), self->press_world);
      /* A non-zero key of its own: the whole drag is one undo step. */
      if (++self->merge_serial == 0)
        self->merge_serial = 1;
      return;
    }
  self->press_door = pl_plan_pick_door (scene, self->storey, self->press_world, DOOR_PICK_PX / self->drag_start.scale);
}

static void
on_primary_update (GtkGestureDrag *gesture, double dx, double dy, gpointer data)
{
  PlPlanView *self = data;
  if (self->drag_mode == PLAN_DRAG_CLICK && hypot (dx, dy) >= DRAG_SLOP)
    self->drag_mode = PLAN_DRAG_PAN;
  if (self->drag_mode == PLAN_DRAG_PAN)
    {
      self->t = self->drag_start;
      pl_plan_transform_resize (&self->t, gtk_widget_get_width (GTK_WIDGET (self)),
                                gtk_widget_get_height (GTK_WIDGET (self)));
      _pl_plan_view_pan (self, dx, dy);
    }
  else if (self->drag_mode == PLAN_DRAG_OBJECT && hypot (dx, dy) >= DRAG_SLOP)
    {
      double sx, sy;
      gtk_gesture_drag_get_start_point (gesture, &sx, &sy);
      drag_object_to (self, to_world (self, sx + dx, sy + dy));
    }
}

static void
on_primary_end (GtkGestureDrag *gesture, double dx, double dy, gpointer data)
{
  PlPlanView *self = data;
  PlScene *scene = _pl_plan_view_scene (self);
  PlanDragMode mode = self->drag_mode;
  /* The release may come before the last motion was seen. */
  if (mode == PLAN_DRAG_PAN || mode == PLAN_DRAG_OBJECT)
    on_primary_update (gesture, dx, dy, self);
  self->drag_mode = PLAN_DRAG_NONE;
  self->drag_object = -1;
  if (mode != PLAN_DRAG_CLICK || scene == NULL)
    return;
  /* A click (no drag). */
  if (!select_tool (self))
    {
      gtk_widget_activate_action (GTK_WIDGET (self), "win.cut-opening", "(sudd)", self->tool, (guint32) self->storey,
                                  self->press_world.x, self->press_world.y);
      return;
    }
  if (self->press_door >= 0)
    gtk_widget_activate_action (GTK_WIDGET (self), "win.toggle-door", "u", (guint32) self->press_door);
  else
    pl_document_set_selected (self->doc, -1);
  self->press_door = -1;
}

/* ---- middle button: pan ---- */

static void
on_middle_begin (GtkGestureDrag *gesture, double x, double y, gpointer data)
{
  PlPlanView *self = data;
  self->drag_start = *pl_plan_view_get_transform (self);
}

static void
on_middle_update (GtkGestureDrag *gesture, double dx, double dy, gpointer data)
{
  PlPlanView *self = data;
  self->t = self->drag_start;
  pl_plan_transform_resize (&self->t, gtk_widget_get_width (GTK_WIDGET (self)),
                            gtk_widget_get_height (GTK_WIDGET (self)));
  _pl_plan_view_pan (self, dx, dy);
}

/* ---- zoom ---- */

static void
on_motion (GtkEventControllerMotion *ctrl, double x, double y, gpointer data)
{
  PlPlanView *self = data;
  self->pointer_x = x;
  self->pointer_y = y;
  self->have_pointer = TRUE;
}

static void
on_leave (GtkEventControllerMotion *ctrl, gpointer data)
{
  PL_PLAN_VIEW (data)->have_pointer = FALSE;
}

static gboolean
on_scroll (GtkEventControllerScroll *ctrl, double dx, double dy, gpointer data)
{
  PlPlanView *self = data;
  GtkWidget *w = GTK_WIDGET (self);
  double x = self->have_pointer ? self->pointer_x : gtk_widget_get_width (w) / 2.0;
  double y = self->have_pointer ? self->pointer_y : gtk_widget_get_height (w) / 2.0;
  /* Smooth deltas come in fractions of a notch. */
  _pl_plan_view_zoom_at (self, x, y, pow (WHEEL_ZOOM, -dy));
  return TRUE;
}

static void
on_zoom_begin (GtkGesture *gesture, GdkEventSequence *sequence, gpointer data)
{
  PlPlanView *self = data;
  self->zoom_start_scale = pl_plan_view_get_transform (self)->scale;
}

static void
on_zoom_scale_changed (GtkGestureZoom *gesture, double scale, gpointer data)
{
  PlPlanView *self = data;
  double cx, cy;
  if (!gtk_gesture_get_bounding_box_center (GTK_GESTURE (gesture), &cx, &cy))
    return;
  double want = self->zoom_start_scale * scale;
  _pl_plan_view_zoom_at (self, cx, cy, want / self->t.scale);
}

/* ---- keys ---- */

static gboolean
on_key_pressed (GtkEventControllerKey *ctrl, guint keyval, guint keycode, GdkModifierType state, gpointer data)
{
  PlPlanView *self = data;
  GtkWidget *w = GTK_WIDGET (self);
  if (state & (GDK_CONTROL_MASK | GDK_ALT_MASK | GDK_SUPER_MASK))
    return FALSE;
  double cx = gtk_widget_get_width (w) / 2.0, cy = gtk_widget_get_height (w) / 2.0;
  switch (keyval)
    {
    case GDK_KEY_plus: case GDK_KEY_equal: case GDK_KEY_KP_Add:
      _pl_plan_view_zoom_at (self, cx, cy, 1.25);
      return TRUE;
    case GDK_KEY_minus: case GDK_KEY_KP_Subtract:
      _pl_plan_view_zoom_at (self, cx, cy, 0.8);
      return TRUE;
    case GDK_KEY_0: case GDK_KEY_KP_0:
      pl_plan_view_fit (self);
      return TRUE;
    case GDK_KEY_Left: case GDK_KEY_KP_Left:
      _pl_plan_view_pan (self, KEY_PAN, 0);
      return TRUE;
    case GDK_KEY_Right: case GDK_KEY_KP_Right:
      _pl_plan_view_pan (self, -KEY_PAN, 0);
      return TRUE;
    case GDK_KEY_Up: case GDK_KEY_KP_Up:
      _pl_plan_view_pan (self, 0, KEY_PAN);
      return TRUE;
    case GDK_KEY_Down: case GDK_KEY_KP_Down:
      _pl_plan_view_pan (self, 0, -KEY_PAN);
      return TRUE;
    case GDK_KEY_Escape:
      if (self->doc && pl_document_get_selected (self->doc) >= 0)
        {
          pl_document_set_selected (self->doc, -1);
          return TRUE;
        }
      return FALSE;
    default:
      /* R, Shift+R and Delete reach the window's bindings. */
      return FALSE;
    }
}

void
_pl_plan_view_init_input (PlPlanView *self)
{
  GtkWidget *widget = GTK_WIDGET (self);

  GtkGesture *primary = gtk_gesture_drag_new ();
  gtk_gesture_single_set_button (GTK_GESTURE_SINGLE (primary), GDK_BUTTON_PRIMARY);
  g_signal_connect (primary, "drag-begin", G_CALLBACK (on_primary_begin), self);
  g_signal_connect (primary, "drag-update", G_CALLBACK (on_primary_update), self);
  g_signal_connect (primary, "drag-end", G_CALLBACK (on_primary_end), self);
  gtk_widget_add_controller (widget, GTK_EVENT_CONTROLLER (primary));

  GtkGesture *middle = gtk_gesture_drag_new ();
  gtk_gesture_single_set_button (GTK_GESTURE_SINGLE (middle), GDK_BUTTON_MIDDLE);
  g_signal_connect (middle, "drag-begin", G_CALLBACK (on_middle_begin), self);
  g_signal_connect (middle, "drag-update", G_CALLBACK (on_middle_update), self);
  g_signal_connect (middle, "drag-end", G_CALLBACK (on_middle_update), self);
  gtk_widget_add_controller (widget, GTK_EVENT_CONTROLLER (middle));

  GtkGesture *zoom = gtk_gesture_zoom_new ();
  g_signal_connect (zoom, "begin", G_CALLBACK (on_zoom_begin), self);
  g_signal_connect (zoom, "scale-changed", G_CALLBACK (on_zoom_scale_changed), self);
  gtk_widget_add_controller (widget, GTK_EVENT_CONTROLLER (zoom));

  GtkEventController *motion = gtk_event_controller_motion_new ();
  g_signal_connect (motion, "motion", G_CALLBACK (on_motion), self);
  g_signal_connect (motion, "enter", G_CALLBACK (on_motion), self);
  g_signal_connect (motion, "leave", G_CALLBACK (on_leave), self);
  gtk_widget_add_controller (widget, motion);

  GtkEventController *scroll = gtk_event_controller_scroll_new (GTK_EVENT_CONTROLLER_SCROLL_VERTICAL);
  g_signal_connect (scroll, "scroll", G_CALLBACK (on_scroll), self);
  gtk_widget_add_controller (widget, scroll);

  GtkEventController *keys = gtk_event_controller_key_new ();
  g_signal_connect (keys, "key-pressed", G_CALLBACK (on_key_pressed), self);
  gtk_widget_add_controller (widget, keys);
}
