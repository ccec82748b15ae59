/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-window-plan-width.c: the plan pane's width, kept as the user sets it
 * (the "plan-position" setting). */
#define G_LOG_DOMAIN "pl-window"
#include "config.h"

#include "pl-window-private.h"

/* The plan's width is kept as the user sets it. The 3D view takes what the
 * window gains or loses (the paned does not resize the plan), but a window
 * too narrow for the plan makes the paned clamp the divider to its largest
 * position: that is not the user's choice, and stored it would keep the
 * plan narrow for good. So a clamped position is not stored, and when the
 * window has room again the plan gets its stored width back. Every other
 * move (a drag, gtk_paned_set_position()) is stored at once. */
static gboolean
plan_clamped (PlWindow *self, int position, int stored)
{
  int least, most;
  g_object_get (self->main_paned, "min-position", &least, "max-position", &most, NULL);
  /* The paned clamps to exactly its bounds; gtk_paned_set_position() takes
   * any value as asked (and is clamped later, at the next allocation). */
  return (position == most && stored > position) || (position == least && stored < position);
}

static void
on_plan_position_notify (GObject *paned, GParamSpec *pspec, gpointer data)
{
  PlWindow *self = PL_WINDOW (data);
  int position = gtk_paned_get_position (GTK_PANED (paned));
  int stored = g_settings_get_int (self->settings, "plan-position");
  if (position != stored && !plan_clamped (self, position, stored))
    g_settings_set_int (self->settings, "plan-position", position);
}

static gboolean
restore_plan_width (gpointer data)
{
  PlWindow *self = PL_WINDOW (data);
  self->plan_restore = 0;
  int most;
  g_object_get (self->main_paned, "max-position", &most, NULL);
  int position = gtk_paned_get_position (self->main_paned);
  int stored = g_settings_get_int (self->settings, "plan-position");
  if (stored > position && position < most)
    gtk_paned_set_position (self->main_paned, MIN (stored, most));
  return G_SOURCE_REMOVE;
}

/* The paned's room changed (the window was resized): from an idle, not
 * while GTK allocates. */
static void
on_plan_room_notify (GObject *paned, GParamSpec *pspec, gpointer data)
{
  PlWindow *self = PL_WINDOW (data);
  if (self->plan_restore == 0)
    self->plan_restore = g_idle_add (restore_plan_width, self);
}

void
_pl_window_init_plan_width (PlWindow *self)
{
  gtk_paned_set_position (self->main_paned, g_settings_get_int (self->settings, "plan-position"));
  g_signal_connect_object (self->main_paned, "notify::position", G_CALLBACK (on_plan_position_notify), self, 0);
  g_signal_connect_object (self->main_paned, "notify::max-position", G_CALLBACK (on_plan_room_notify), self, 0);
}
