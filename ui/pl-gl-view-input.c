/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-gl-view-input.c: the 3D view's camera, walking, looking, clicking and
 * the tour (pl-gl-view.h). The frame clock runs only while a walking key is
 * held or the tour plays. */
#define G_LOG_DOMAIN "pl-gl-view"
#include "config.h"

#include <math.h>

#include "pl-gl-view-private.h"
#include "pl-walk.h"

/* Walking: metres per second, running with Shift; turning and looking. */
#define WALK_SPEED    1.4
#define RUN_FACTOR    2.5
#define TURN_SPEED    (G_PI / 2)        /* radians per second with the arrow keys */
#define LOOK_PER_PX   0.005             /* radians per pixel dragged */
#define PITCH_LIMIT   1.4
#define DRAG_SLOP     4.0               /* pixels before a press becomes a drag */

typedef enum {
  KEY_FORWARD = 1 << 0,
  KEY_BACK    = 1 << 1,
  KEY_LEFT    = 1 << 2,   /* strafe */
  KEY_RIGHT   = 1 << 3,
  KEY_TURN_L  = 1 << 4,
  KEY_TURN_R  = 1 << 5,
  KEY_UP      = 1 << 6,   /* look */
  KEY_DOWN    = 1 << 7,
} WalkKey;

static void ensure_ticking (PlGlView *self);

/* ---- camera ---- */

static PlVec3
current_eye (PlGlView *self)
{
  return self->playing ? self->tour_eye : pl_walker_eye (&self->walker);
}

void
pl_gl_view_get_view (PlGlView *self, PlView *out)
{
  int w = MAX (gtk_widget_get_width (GTK_WIDGET (self)), 1);
  int h = MAX (gtk_widget_get_height (GTK_WIDGET (self)), 1);
  out->eye = current_eye (self);
  out->yaw = self->yaw;
  out->pitch = self->pitch;
  out->aspect = (double) w / h;
  /* The field of view is horizontal. A view taller than wide keeps it
   * vertically instead, so a narrow pane is not stretched top to bottom. */
  out->fov = out->aspect < 1 ? 2 * atan (tan (self->fov / 2) * out->aspect) : self->fov;
  out->near = 0.05;
  out->far = 500.0;
  out->storey = self->walker.storey;
}

void
_pl_gl_view_camera_changed (PlGlView *self)
{
  gtk_gl_area_queue_render (GTK_GL_AREA (self));
  _pl_gl_view_emit_view_changed (self);
}

gboolean
pl_gl_view_set_camera (PlGlView *self, PlVec3 eye, double yaw, double pitch)
{
  PlScene *scene = self->doc ? pl_document_get_scene (self->doc) : NULL;
  if (scene == NULL || !pl_walker_place_eye (&self->walker, scene, eye))
    return FALSE;
  self->placed = TRUE;
  self->yaw = remainder (yaw, 2 * G_PI);
  self->pitch = CLAMP (pitch, -PITCH_LIMIT, PITCH_LIMIT);
  self->tour_eye = eye;
  _pl_gl_view_camera_changed (self);
  return TRUE;
}

void
pl_gl_view_reset_camera (PlGlView *self)
{
  PlScene *scene = self->doc ? pl_document_get_scene (self->doc) : NULL;
  self->placed = FALSE;
  if (scene == NULL)
    return;
  const PlPath *tour = pl_document_get_tour (self->doc);
  if (tour != NULL && tour->keys.n > 0)
    {
      const PlKeyFrame *k = &tour->keys.v[0];
      self->fov = tour->fov;
      if (pl_gl_view_set_camera (self, k->eye, k->yaw, k->pitch))
        return;
    }
  /* No tour: the middle of the first cell of the ground floor, looking east. */
  for (guint i = 0; i < scene->cells.n; i++)
    {
      const PlCell *c = &scene->cells.v[i];
      PlVec2 mid = pl_vec2 ((c->bounds.min.x + c->bounds.max.x) / 2, (c->bounds.min.y + c->bounds.max.y) / 2);
      if (c->storey == 0 && pl_walker_place (&self->walker, scene, 0, mid))
        {
          self->placed = TRUE;
          self->yaw = 0;
          self->pitch = 0;
          break;
        }
    }
  _pl_gl_view_camera_changed (self);
}

gboolean
pl_gl_view_walk (PlGlView *self, double forward, double right)
{
  PlScene *scene = self->doc ? pl_document_get_scene (self->doc) : NULL;
  if (scene == NULL || !self->placed || self->playing)
    return FALSE;
  double c = cos (self->yaw), s = sin (self->yaw);
  /* right = (sin yaw, -cos yaw): the renderer's convention. */
  PlVec2 d = pl_vec2 (forward * c + right * s, forward * s - right * c);
  gboolean moved = pl_walker_move (&self->walker, scene, d, PL_WALK_RADIUS);
  if (moved)
    _pl_gl_view_camera_changed (self);
  return moved;
}

void
pl_gl_view_ray (PlGlView *self, double x, double y, PlVec3 *eye, PlVec3 *dir)
{
  PlView v;
  pl_gl_view_get_view (self, &v);
  int w = MAX (gtk_widget_get_width (GTK_WIDGET (self)), 1);
  int h = MAX (gtk_widget_get_height (GTK_WIDGET (self)), 1);
  double nx = 2 * x / w - 1, ny = 1 - 2 * y / h;
  double th = tan (v.fov / 2), tv = th / v.aspect;
  double cy = cos (v.yaw), sy = sin (v.yaw), cp = cos (v.pitch), sp = sin (v.pitch);
  PlVec3 f = pl_vec3 (cp * cy, cp * sy, sp);
  PlVec3 r = pl_vec3 (sy, -cy, 0);
  PlVec3 u = pl_vec3 (-sp * cy, -sp * sy, cp);
  *eye = v.eye;
  *dir = pl_vec3_add (f, pl_vec3_add (pl_vec3_scale (r, nx * th), pl_vec3_scale (u, ny * tv)));
}

/* ---- tour ---- */

gboolean
pl_gl_view_get_playing (PlGlView *self)
{
  return self->playing;
}

gboolean
pl_gl_view_set_playing (PlGlView *self, gboolean playing)
{
  const PlPath *tour = self->doc ? pl_document_get_tour (self->doc) : NULL;
  gboolean wanted = !!playing;
  playing = wanted && tour != NULL && tour->keys.n > 0;
  if (playing == self->playing)
    return playing == wanted;
  self->playing = playing;
  if (playing)
    {
      self->tour_start_us = -1;   /* set on the first tick */
      self->tour_frame = 0;
      self->fov = tour->fov;
      ensure_ticking (self);
    }
  else
    self->tour_frame = -1;
  _pl_gl_view_notify_playing (self);
  _pl_gl_view_camera_changed (self);
  return playing == wanted;
}

/* Shows the tour as it is at `now`: the camera between the path's two
 * frames around that moment, so it moves at the frame clock's rate rather
 * than jumping at the path's (about 7 frames a second for the department).
 * FALSE once past the end. */
static gboolean
tour_step (PlGlView *self, gint64 now)
{
  const PlPath *tour = pl_document_get_tour (self->doc);
  PlScene *scene = pl_document_get_scene (self->doc);
  if (tour == NULL || scene == NULL)
    return FALSE;
  if (self->tour_start_us < 0)
    self->tour_start_us = now;
  double duration = tour->keys.v[tour->keys.n - 1].t - tour->keys.v[0].t;
  double elapsed = (now - self->tour_start_us) / 1e6 * self->tour_speed;
  guint last = tour->frames > 0 ? tour->frames - 1 : 0;
  double x = duration > 0 ? MIN (elapsed / duration * last, (double) last) : last;
  guint f0 = (guint) floor (x), f1 = MIN (f0 + 1, last);
  double u = x - f0;
  PlVec3 e0, e1;
  double yaw0, yaw1, pitch0, pitch1;
  pl_path_sample (tour, f0, &e0, &yaw0, &pitch0);
  pl_path_sample (tour, f1, &e1, &yaw1, &pitch1);
  PlVec3 eye = pl_vec3_add (e0, pl_vec3_scale (pl_vec3_sub (e1, e0), u));
  self->tour_eye = eye;
  self->yaw = remainder (yaw0 + remainder (yaw1 - yaw0, 2 * G_PI) * u, 2 * G_PI);
  self->pitch = pitch0 + (pitch1 - pitch0) * u;
  self->tour_frame = (gint) MIN (floor (x + 0.5), (double) last);
  pl_walker_place_eye (&self->walker, scene, eye);
  _pl_gl_view_camera_changed (self);
  return x < last && duration > 0;
}

void
pl_gl_view_set_tour_speed (PlGlView *self, double speed)
{
  self->tour_speed = speed > 0 ? speed : 1.0;
}

/* ---- frame clock ---- */

static gboolean
tick_cb (GtkWidget *widget, GdkFrameClock *clock, gpointer data)
{
  PlGlView *self = PL_GL_VIEW (widget);
  gint64 now = gdk_frame_clock_get_frame_time (clock);
  double dt = self->last_tick_us > 0 ? CLAMP ((now - self->last_tick_us) / 1e6, 0.0, 0.1) : 0.0;
  self->last_tick_us = now;

  if (self->playing)
    {
      if (!tour_step (self, now))
        pl_gl_view_set_playing (self, FALSE);
    }
  else if (self->keys != 0 && dt > 0)
    {
      double speed = WALK_SPEED * (self->running ? RUN_FACTOR : 1.0) * dt;
      double fwd = ((self->keys & KEY_FORWARD) ? 1 : 0) - ((self->keys & KEY_BACK) ? 1 : 0);
      double side = ((self->keys & KEY_RIGHT) ? 1 : 0) - ((self->keys & KEY_LEFT) ? 1 : 0);
      double turn = ((self->keys & KEY_TURN_L) ? 1 : 0) - ((self->keys & KEY_TURN_R) ? 1 : 0);
      double look = ((self->keys & KEY_UP) ? 1 : 0) - ((self->keys & KEY_DOWN) ? 1 : 0);
      if (turn != 0 || look != 0)
        {
          self->yaw = remainder (self->yaw + turn * TURN_SPEED * dt, 2 * G_PI);
          self->pitch = CLAMP (self->pitch + look * TURN_SPEED * 0.5 * dt, -PITCH_LIMIT, PITCH_LIMIT);
          _pl_gl_view_camera_changed (self);
        }
      if (fwd != 0 || side != 0)
        pl_gl_view_walk (self, fwd * speed, side * speed);
    }

  if (!self->playing && self->keys == 0)
    {
      /* Idle: nothing left to animate, so the frame clock may sleep. */
      self->tick_id = 0;
      self->last_tick_us = 0;
      return G_SOURCE_REMOVE;
    }
  return G_SOURCE_CONTINUE;
}

static void
ensure_ticking (PlGlView *self)
{
  if (self->tick_id == 0)
    self->tick_id = gtk_widget_add_tick_callback (GTK_WIDGET (self), tick_cb, NULL, NULL);
}

/* ---- input ---- */

static guint
key_for (guint keyval)
{
  switch (gdk_keyval_to_lower (keyval))
    {
    case GDK_KEY_w: case GDK_KEY_Up: case GDK_KEY_KP_Up: return KEY_FORWARD;
    case GDK_KEY_s: case GDK_KEY_Down: case GDK_KEY_KP_Down: return KEY_BACK;
    case GDK_KEY_a: return KEY_LEFT;
    case GDK_KEY_d: return KEY_RIGHT;
    case GDK_KEY_Left: case GDK_KEY_KP_Left: return KEY_TURN_L;
    case GDK_KEY_Right: case GDK_KEY_KP_Right: return KEY_TURN_R;
    case GDK_KEY_Page_Up: return KEY_UP;
    case GDK_KEY_Page_Down: return KEY_DOWN;
    default: return 0;
    }
}

static gboolean
on_key_pressed (GtkEventControllerKey *ctrl, guint keyval, guint keycode, GdkModifierType state, gpointer data)
{
  PlGlView *self = data;
  if (state & (GDK_CONTROL_MASK | GDK_ALT_MASK | GDK_SUPER_MASK))
    return FALSE;
  self->running = (state & GDK_SHIFT_MASK) != 0 || keyval == GDK_KEY_Shift_L || keyval == GDK_KEY_Shift_R;
  /* Space would only "activate" this view (GtkWindow binds it so): here it plays the tour. */
  if (keyval == GDK_KEY_space || keyval == GDK_KEY_KP_Space)
    {
      gtk_widget_activate_action (GTK_WIDGET (self), "win.play", NULL);
      return TRUE;
    }
  guint k = key_for (keyval);
  if (k == 0)
    return FALSE;
  self->keys |= k;
  ensure_ticking (self);
  return TRUE;
}

static void
on_key_released (GtkEventControllerKey *ctrl, guint keyval, guint keycode, GdkModifierType state, gpointer data)
{
  PlGlView *self = data;
  if (keyval == GDK_KEY_Shift_L || keyval == GDK_KEY_Shift_R)
    self->running = FALSE;
  self->keys &= ~key_for (keyval);
}

static void
on_focus_leave (GtkEventControllerFocus *ctrl, gpointer data)
{
  PlGlView *self = data;
  /* A key released while another widget has focus never reaches us. */
  self->keys = 0;
}

static void
on_drag_begin (GtkGestureDrag *gesture, double x, double y, gpointer data)
{
  PlGlView *self = data;
  self->drag_yaw = self->yaw;
  self->drag_pitch = self->pitch;
  self->dragged = FALSE;
  gtk_widget_grab_focus (GTK_WIDGET (self));
}

static void
on_drag_update (GtkGestureDrag *gesture, double dx, double dy, gpointer data)
{
  PlGlView *self = data;
  if (!self->dragged && hypot (dx, dy) < DRAG_SLOP)
    return;
  self->dragged = TRUE;
  if (self->playing)
    return;
  self->yaw = remainder (self->drag_yaw - dx * LOOK_PER_PX, 2 * G_PI);
  self->pitch = CLAMP (self->drag_pitch - dy * LOOK_PER_PX, -PITCH_LIMIT, PITCH_LIMIT);
  _pl_gl_view_camera_changed (self);
}

/* The cell the eye is in on the view's storey, for tracing rays. */
static gboolean
eye_cell (PlGlView *self, PlScene *scene, guint *cell)
{
  PlVec3 eye = current_eye (self);
  return pl_scene_locate (scene, self->walker.storey, pl_vec2 (eye.x, eye.y), cell, 1) > 0;
}

static void
on_click_released (GtkGestureClick *gesture, int n_press, double x, double y, gpointer data)
{
  PlGlView *self = data;
  PlScene *scene = self->doc ? pl_document_get_scene (self->doc) : NULL;
  guint cell;
  if (scene == NULL || self->dragged || !self->placed || !eye_cell (self, scene, &cell))
    return;
  PlVec3 eye, dir;
  PlRayHit hit;
  pl_gl_view_ray (self, x, y, &eye, &dir);
  pl_walk_trace (scene, cell, eye, dir, &hit);

  gboolean select_tool = g_strcmp0 (self->tool, "select") == 0;
  if (select_tool && n_press == 2)
    {
      if (hit.kind == PL_RAY_DOOR)
        gtk_widget_activate_action (GTK_WIDGET (self), "win.toggle-door", "u", (guint32) hit.opening);
    }
  else if (select_tool && n_press == 1)
    {
      double max = hit.kind == PL_RAY_NONE ? 1e9 : hit.distance;
      gint object = pl_walk_pick_object (scene, self->walker.storey, eye, dir, max,
                                         self->have_set ? &self->set.objects : NULL, NULL);
      pl_document_set_selected (self->doc, object);
    }
  else if (!select_tool && n_press == 1 && hit.kind == PL_RAY_WALL)
    gtk_widget_activate_action (GTK_WIDGET (self), "win.cut-opening", "(sudd)", self->tool,
                                (guint32) self->walker.storey, hit.point.x, hit.point.y);
}

static gboolean
on_scroll (GtkEventControllerScroll *ctrl, double dx, double dy, gpointer data)
{
  PlGlView *self = data;
  /* One notch of the wheel walks half a metre. */
  pl_gl_view_walk (self, -dy * 0.5, 0);
  return TRUE;
}

void
_pl_gl_view_init_input (PlGlView *self)
{
  GtkWidget *widget = GTK_WIDGET (self);
  GtkEventController *keys = gtk_event_controller_key_new ();
  g_signal_connect (keys, "key-pressed", G_CALLBACK (on_key_pressed), self);
  g_signal_connect (keys, "key-released", G_CALLBACK (on_key_released), self);
  gtk_widget_add_controller (widget, keys);

  GtkEventController *focus = gtk_event_controller_focus_new ();
  g_signal_connect (focus, "leave", G_CALLBACK (on_focus_leave), self);
  gtk_widget_add_controller (widget, focus);

  GtkGesture *drag = gtk_gesture_drag_new ();
  gtk_gesture_single_set_button (GTK_GESTURE_SINGLE (drag), GDK_BUTTON_PRIMARY);
  g_signal_connect (drag, "drag-begin", G_CALLBACK (on_drag_begin), self);
  g_signal_connect (drag, "drag-update", G_CALLBACK (on_drag_update), self);
  gtk_widget_add_controller (widget, GTK_EVENT_CONTROLLER (drag));

  GtkGesture *click = gtk_gesture_click_new ();
  gtk_gesture_single_set_button (GTK_GESTURE_SINGLE (click), GDK_BUTTON_PRIMARY);
  g_signal_connect (click, "released", G_CALLBACK (on_click_released), self);
  gtk_widget_add_controller (widget, GTK_EVENT_CONTROLLER (click));

  GtkEventController *scroll = gtk_event_controller_scroll_new (GTK_EVENT_CONTROLLER_SCROLL_VERTICAL |
                                                                GTK_EVENT_CONTROLLER_SCROLL_DISCRETE);
  g_signal_connect (scroll, "scroll", G_CALLBACK (on_scroll), self);
  gtk_widget_add_controller (widget, scroll);
}
