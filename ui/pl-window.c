/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-window"
#include "config.h"

#include <glib/gi18n.h>

#include "pl-window-private.h"
#include "pl-application.h"
#include "pl-catalog.h"
#include "pl-scene-io.h"
#include "pl-plan-view.h"
#include "pl-stats-panel.h"
#include "pl-teaching-panel.h"

G_DEFINE_FINAL_TYPE (PlWindow, pl_window, GTK_TYPE_APPLICATION_WINDOW)

enum {
  PROP_0,
  PROP_METHOD,
  PROP_TOOL,
  PROP_PLAYING,
  PROP_SIDE_PANEL_VISIBLE,
  PROP_SIDE_PAGE,
  N_PROPS
};
static GParamSpec *props[N_PROPS];

/* The method selector's rows, in order; vfc-circle shows as the VFC row. */
static const char *const method_rows[] = { "none", "vfc-box", "pvs+vfc", "dv-object", "dv-polygon" };

static guint
method_row (const char *name)
{
  if (g_strcmp0 (name, "vfc-circle") == 0)
    return 1;
  for (guint i = 0; i < G_N_ELEMENTS (method_rows); i++)
    if (g_strcmp0 (name, method_rows[i]) == 0)
      return i;
  return 3;
}

/* ---- keeping the widgets current ---- */

static void
update_title (PlWindow *self)
{
  PlScene *scene = pl_document_get_scene (self->doc);
  const char *title = scene ? pl_document_get_title (self->doc) : _("Portolan");
  g_autofree char *shown = pl_document_get_dirty (self->doc) ? g_strdup_printf ("• %s", title) : g_strdup (title);
  gtk_label_set_label (self->title_label, shown);
  g_autofree char *window_title = scene ? g_strdup_printf (_("%s — Portolan"), shown) : g_strdup (_("Portolan"));
  gtk_window_set_title (GTK_WINDOW (self), window_title);

  GFile *file = pl_document_get_file (self->doc);
  g_autoptr (GFile) parent = file ? g_file_get_parent (file) : NULL;
  g_autofree char *dir = parent ? g_file_get_parse_name (parent) : NULL;
  gtk_label_set_label (self->subtitle_label, dir ? dir : "");
  gtk_widget_set_visible (GTK_WIDGET (self->subtitle_label), dir != NULL);
  gtk_widget_set_visible (self->empty_label, scene == NULL);
  gtk_widget_action_set_enabled (GTK_WIDGET (self), "win.save", scene != NULL);
  gtk_widget_action_set_enabled (GTK_WIDGET (self), "win.save-as", scene != NULL);
}

const char *
_pl_window_type_label (PlWindow *self, gint type)
{
  PlScene *scene = pl_document_get_scene (self->doc);
  if (scene == NULL || type < 0 || (guint) type >= pl_catalog_n_types (scene->catalog))
    return _("Object");
  return pl_catalog_panel_type_label (pl_catalog_get (scene->catalog, (guint) type));
}

/* "Move Desk", "Open Door", ...: what a step of the undo stack did. */
static char *
command_label (PlWindow *self, const PlCommand *c, gboolean done)
{
  PlScene *scene = pl_document_get_scene (self->doc);
  gint subject = pl_command_get_subject (c);
  const char *type = _pl_window_type_label (self, pl_command_get_subject_type (c));
  switch (pl_command_get_kind (c))
    {
    case PL_COMMAND_MOVE: return g_strdup_printf (_("Move %s"), type);
    case PL_COMMAND_ROTATE: return g_strdup_printf (_("Turn %s"), type);
    case PL_COMMAND_ADD: return g_strdup_printf (_("Add %s"), type);
    case PL_COMMAND_DELETE: return g_strdup_printf (_("Delete %s"), type);
    case PL_COMMAND_DOOR:
      {
        /* Done: the door is in the state the step made; not done: the other. */
        gboolean open = subject >= 0 && (guint) subject < scene->openings.n && scene->openings.v[subject].open;
        return g_strdup (open == done ? _("Open Door") : _("Close Door"));
      }
    case PL_COMMAND_CUT_OPENING:
      if (subject >= 0 && (guint) subject < scene->openings.n)
        return g_strdup (scene->openings.v[subject].kind == PL_OPENING_DOOR ? _("Cut Door") : _("Cut Window"));
      return g_strdup (_("Cut Opening"));
    }
  return g_strdup ("");
}

static void
update_undo (PlWindow *self)
{
  GtkWidget *w = GTK_WIDGET (self);
  gboolean can_undo = pl_document_can_undo (self->doc), can_redo = pl_document_can_redo (self->doc);
  gtk_widget_action_set_enabled (w, "win.undo", can_undo);
  gtk_widget_action_set_enabled (w, "win.redo", can_redo);
  /* The tooltips say what would be undone or redone. */
  const PlCommand *u = pl_document_peek_undo (self->doc), *r = pl_document_peek_redo (self->doc);
  g_autofree char *ul = u ? command_label (self, u, TRUE) : NULL;
  g_autofree char *rl = r ? command_label (self, r, FALSE) : NULL;
  g_autofree char *ut = ul ? g_strdup_printf (_("Undo %s (Ctrl+Z)"), ul) : g_strdup (_("Undo (Ctrl+Z)"));
  g_autofree char *rt = rl ? g_strdup_printf (_("Redo %s (Shift+Ctrl+Z)"), rl) : g_strdup (_("Redo (Shift+Ctrl+Z)"));
  gtk_widget_set_tooltip_text (self->undo_button, ut);
  gtk_widget_set_tooltip_text (self->redo_button, rt);
  update_title (self);
}

/* The statistics panel shows the PVS; the window keeps its actions current. */
static void
update_pvs (PlWindow *self)
{
  gboolean computing = pl_document_is_computing_pvs (self->doc);
  gtk_widget_action_set_enabled (GTK_WIDGET (self), "win.recompute-pvs",
                                 !computing && pl_document_get_scene (self->doc) != NULL);
  gtk_widget_action_set_enabled (GTK_WIDGET (self), "win.cancel-pvs", computing);
}

static void
on_document_changed (PlDocument *doc, guint flags, gpointer changes, gpointer data)
{
  PlWindow *self = data;
  if (flags & PL_DOCUMENT_PVS)
    update_pvs (self);
  if (flags & PL_DOCUMENT_SCENE)
    update_title (self);
}

static void
on_document_notify (GObject *object, GParamSpec *pspec, gpointer data)
{
  update_undo (PL_WINDOW (data));
}

/* ---- properties ---- */

static void
set_method (PlWindow *self, const char *name)
{
  PlCullMethod method;
  if (name == NULL || !pl_cull_method_from_name (name, &method) || g_strcmp0 (name, self->method) == 0)
    return;
  g_free (self->method);
  self->method = g_strdup (name);
  pl_gl_view_set_method (self->gl_view, method);
  guint row = method_row (name);
  if (gtk_drop_down_get_selected (self->method_dropdown) != row)
    gtk_drop_down_set_selected (self->method_dropdown, row);
  /* Choosing PVS + VFC asks for a PVS. */
  if (method == PL_CULL_PVS_VFC && pl_document_get_pvs (self->doc) == NULL)
    pl_document_compute_pvs (self->doc);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_METHOD]);
}

static void
on_method_selected (GObject *dropdown, GParamSpec *pspec, gpointer data)
{
  PlWindow *self = data;
  guint row = gtk_drop_down_get_selected (self->method_dropdown);
  if (row < G_N_ELEMENTS (method_rows) && row != method_row (self->method))
    set_method (self, method_rows[row]);
}

static void
set_tool (PlWindow *self, const char *tool)
{
  if (g_strcmp0 (tool, "select") != 0 && g_strcmp0 (tool, "door") != 0 && g_strcmp0 (tool, "window") != 0)
    return;
  if (g_strcmp0 (tool, self->tool) == 0)
    return;
  g_free (self->tool);
  self->tool = g_strdup (tool);
  pl_gl_view_set_tool (self->gl_view, tool);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_TOOL]);
}

static void
set_side_panel_visible (PlWindow *self, gboolean visible)
{
  visible = !!visible;
  if (visible == self->side_panel_visible)
    return;
  self->side_panel_visible = visible;
  gtk_widget_set_visible (self->side_panel, visible);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_SIDE_PANEL_VISIBLE]);
}

/* "statistics", "teaching" or "editing": the page of the side panel shown
 * (remembered in the settings; win.show-page also shows the panel). */
static void
set_side_page (PlWindow *self, const char *page)
{
  if (page == NULL || gtk_stack_get_child_by_name (self->side_stack, page) == NULL)
    return;
  if (g_strcmp0 (gtk_stack_get_visible_child_name (self->side_stack), page) != 0)
    gtk_stack_set_visible_child_name (self->side_stack, page);
}

static void
on_side_page_notify (GObject *stack, GParamSpec *pspec, gpointer data)
{
  g_object_notify_by_pspec (G_OBJECT (data), props[PROP_SIDE_PAGE]);
}

static void
pl_window_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  PlWindow *self = PL_WINDOW (object);
  switch (prop_id)
    {
    case PROP_METHOD: g_value_set_string (value, self->method); break;
    case PROP_TOOL: g_value_set_string (value, self->tool); break;
    case PROP_PLAYING: g_value_set_boolean (value, self->gl_view && pl_gl_view_get_playing (self->gl_view)); break;
    case PROP_SIDE_PANEL_VISIBLE: g_value_set_boolean (value, self->side_panel_visible); break;
    case PROP_SIDE_PAGE: g_value_set_string (value, gtk_stack_get_visible_child_name (self->side_stack)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
pl_window_set_property (GObject *object, guint prop_id, const GValue *value, GParamSpec *pspec)
{
  PlWindow *self = PL_WINDOW (object);
  switch (prop_id)
    {
    case PROP_METHOD: set_method (self, g_value_get_string (value)); break;
    case PROP_TOOL: set_tool (self, g_value_get_string (value)); break;
    case PROP_PLAYING:
      if (!pl_gl_view_set_playing (self->gl_view, g_value_get_boolean (value)))
        _pl_window_show_message (self, _("This scene has no tour to play."));
      break;
    case PROP_SIDE_PANEL_VISIBLE: set_side_panel_visible (self, g_value_get_boolean (value)); break;
    case PROP_SIDE_PAGE: set_side_page (self, g_value_get_string (value)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
on_playing_notify (GObject *view, GParamSpec *pspec, gpointer data)
{
  PlWindow *self = data;
  gboolean playing = pl_gl_view_get_playing (self->gl_view);
  gtk_button_set_icon_name (GTK_BUTTON (self->play_button),
                            playing ? "media-playback-pause-symbolic" : "media-playback-start-symbolic");
  gtk_widget_set_tooltip_text (self->play_button, playing ? _("Pause the tour (Space)") : _("Play the tour (Space)"));
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_PLAYING]);
  gtk_widget_action_set_enabled (GTK_WIDGET (self), "win.reset-view", !playing);
}

/* ---- messages ---- */

static gboolean
hide_message (gpointer data)
{
  PlWindow *self = data;
  self->message_timeout = 0;
  gtk_revealer_set_reveal_child (self->message_revealer, FALSE);
  return G_SOURCE_REMOVE;
}

static void
on_message_close (PlWindow *self)
{
  g_clear_handle_id (&self->message_timeout, g_source_remove);
  hide_message (self);
}

void
_pl_window_show_message (PlWindow *self, const char *text)
{
  gtk_label_set_label (self->message_label, text);
  gtk_revealer_set_reveal_child (self->message_revealer, TRUE);
  g_clear_handle_id (&self->message_timeout, g_source_remove);
  self->message_timeout = g_timeout_add_seconds (4, hide_message, self);
}

/* ---- settings ---- */

static void
apply_render_settings (PlWindow *self)
{
  g_autofree char *lighting = g_settings_get_string (self->settings, "lighting");
  pl_gl_view_set_lighting (self->gl_view, g_strcmp0 (lighting, "software") == 0 ? PL_LIGHTING_SW : PL_LIGHTING_HW);
  pl_gl_view_set_illumination (self->gl_view, g_settings_get_boolean (self->settings, "illumination-textures"));
  pl_document_set_autosave_interval (self->doc, self->benchmark ? 0 : g_settings_get_uint (self->settings,
                                                                                          "autosave-interval"));
}

static void
on_settings_changed (GSettings *settings, const char *key, gpointer data)
{
  apply_render_settings (PL_WINDOW (data));
}

static void
save_window_state (PlWindow *self)
{
  int w, h;
  gtk_window_get_default_size (GTK_WINDOW (self), &w, &h);
  g_settings_set_int (self->settings, "window-width", w);
  g_settings_set_int (self->settings, "window-height", h);
  g_settings_set_boolean (self->settings, "window-maximized", gtk_window_is_maximized (GTK_WINDOW (self)));
  int width = gtk_widget_get_width (GTK_WIDGET (self));
  if (self->side_panel_visible && width > 0)
    g_settings_set_int (self->settings, "side-panel-width", width - gtk_paned_get_position (self->side_paned));
}

static gboolean
pl_window_close_request (GtkWindow *window)
{
  PlWindow *self = PL_WINDOW (window);
  if (!_pl_window_close_request (window))
    return TRUE;   /* asking about unsaved changes first */
  save_window_state (self);
  return GTK_WINDOW_CLASS (pl_window_parent_class)->close_request (window);
}

static void
on_map (GtkWidget *widget, gpointer data)
{
  PlWindow *self = PL_WINDOW (widget);
  int panel = g_settings_get_int (self->settings, "side-panel-width");
  int width = gtk_widget_get_width (widget);
  int height;
  if (width <= 0)
    gtk_window_get_default_size (GTK_WINDOW (self), &width, &height);
  if (panel > 0 && width > panel)
    gtk_paned_set_position (self->side_paned, width - panel);
  gtk_widget_grab_focus (GTK_WIDGET (self->gl_view));
}

/* ---- simple actions ---- */

static void
undo_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  const PlCommand *c = pl_document_peek_undo (self->doc);
  g_autofree char *label = c ? command_label (self, c, TRUE) : NULL;
  if (pl_document_undo (self->doc))
    {
      g_autofree char *msg = g_strdup_printf (_("Undone: %s"), label);
      _pl_window_show_message (self, msg);
    }
}

static void
redo_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  const PlCommand *c = pl_document_peek_redo (self->doc);
  g_autofree char *label = c ? command_label (self, c, FALSE) : NULL;
  if (pl_document_redo (self->doc))
    {
      g_autofree char *msg = g_strdup_printf (_("Redone: %s"), label);
      _pl_window_show_message (self, msg);
    }
}

static void
reset_view_action (GtkWidget *widget, const char *name, GVariant *param)
{
  pl_gl_view_reset_camera (PL_WINDOW (widget)->gl_view);
}

static void
show_page_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  set_side_page (self, g_variant_get_string (param, NULL));
  set_side_panel_visible (self, TRUE);
}

static void
recompute_pvs_action (GtkWidget *widget, const char *name, GVariant *param)
{
  pl_document_compute_pvs (PL_WINDOW (widget)->doc);
}

static void
cancel_pvs_action (GtkWidget *widget, const char *name, GVariant *param)
{
  pl_document_cancel_pvs (PL_WINDOW (widget)->doc);
}

/* ---- object ---- */

static void
pl_window_dispose (GObject *object)
{
  PlWindow *self = PL_WINDOW (object);
  _pl_window_dispose_files (self);
  g_clear_handle_id (&self->plan_restore, g_source_remove);
  g_clear_handle_id (&self->message_timeout, g_source_remove);
  if (self->doc)
    g_signal_handlers_disconnect_by_data (self->doc, self);
  g_clear_object (&self->doc);
  g_clear_object (&self->settings);
  G_OBJECT_CLASS (pl_window_parent_class)->dispose (object);
}

static void
pl_window_finalize (GObject *object)
{
  PlWindow *self = PL_WINDOW (object);
  g_free (self->method);
  g_free (self->tool);
  g_free (self->last_error);
  G_OBJECT_CLASS (pl_window_parent_class)->finalize (object);
}

static void
pl_window_class_init (PlWindowClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  GtkWindowClass *window_class = GTK_WINDOW_CLASS (klass);

  object_class->dispose = pl_window_dispose;
  object_class->finalize = pl_window_finalize;
  object_class->get_property = pl_window_get_property;
  object_class->set_property = pl_window_set_property;
  window_class->close_request = pl_window_close_request;

  props[PROP_METHOD] = g_param_spec_string ("method", NULL, NULL, "dv-object",
                                            G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_TOOL] = g_param_spec_string ("tool", NULL, NULL, "select",
                                          G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_PLAYING] = g_param_spec_boolean ("playing", NULL, NULL, FALSE,
                                              G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_SIDE_PANEL_VISIBLE] = g_param_spec_boolean ("side-panel-visible", NULL, NULL, TRUE,
                                                         G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY |
                                                         G_PARAM_STATIC_STRINGS);
  props[PROP_SIDE_PAGE] = g_param_spec_string ("side-page", NULL, NULL, "statistics",
                                               G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, props);

  g_type_ensure (PL_TYPE_GL_VIEW);
  g_type_ensure (PL_TYPE_CATALOG_PANEL);
  gtk_widget_class_set_template_from_resource (widget_class, "/org/portolan/Portolan/ui/pl-window.ui");
  gtk_widget_class_bind_template_child (widget_class, PlWindow, title_label);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, subtitle_label);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, method_dropdown);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, play_button);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, undo_button);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, redo_button);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, side_paned);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, main_paned);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, plan_view_slot);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, stats_slot);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, teaching_slot);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, side_panel);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, gl_view);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, empty_label);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, message_revealer);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, message_label);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, side_stack);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, catalog_panel);
  gtk_widget_class_bind_template_child (widget_class, PlWindow, recent_menu);
  gtk_widget_class_bind_template_callback (widget_class, on_message_close);

  /* Every command is an action, accelerators beside them. */
  gtk_widget_class_install_action (widget_class, "win.undo", NULL, undo_action);
  gtk_widget_class_install_action (widget_class, "win.redo", NULL, redo_action);
  gtk_widget_class_install_action (widget_class, "win.reset-view", NULL, reset_view_action);
  gtk_widget_class_install_action (widget_class, "win.recompute-pvs", NULL, recompute_pvs_action);
  gtk_widget_class_install_action (widget_class, "win.cancel-pvs", NULL, cancel_pvs_action);
  gtk_widget_class_install_property_action (widget_class, "win.method", "method");
  gtk_widget_class_install_property_action (widget_class, "win.tool", "tool");
  gtk_widget_class_install_property_action (widget_class, "win.play", "playing");
  gtk_widget_class_install_property_action (widget_class, "win.side-panel", "side-panel-visible");
  gtk_widget_class_install_action (widget_class, "win.show-page", "s", show_page_action);

  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_z, GDK_CONTROL_MASK, "win.undo", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_z, GDK_CONTROL_MASK | GDK_SHIFT_MASK, "win.redo", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_Z, GDK_CONTROL_MASK | GDK_SHIFT_MASK, "win.redo", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_y, GDK_CONTROL_MASK, "win.redo", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_Home, 0, "win.reset-view", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_space, 0, "win.play", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_F9, 0, "win.side-panel", NULL);
  /* The actions of teaching mode and of the statistics panel, which add
   * them to the window: their keys work whichever page is shown. */
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_t, GDK_CONTROL_MASK, "win.trace-capture", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_Right, GDK_ALT_MASK, "win.trace-next", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_Left, GDK_ALT_MASK, "win.trace-prev", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_e, GDK_CONTROL_MASK, "win.export-stats", NULL);
  for (guint i = 0; i < G_N_ELEMENTS (method_rows); i++)
    gtk_widget_class_add_binding_action (widget_class, GDK_KEY_1 + i, GDK_CONTROL_MASK, "win.method",
                                         "s", method_rows[i]);

  _pl_window_class_init_files (widget_class);
  _pl_window_class_init_edit (widget_class);
}

static void
pl_window_init (PlWindow *self)
{
  self->method = g_strdup ("dv-object");
  self->tool = g_strdup ("select");
  self->side_panel_visible = TRUE;
  gtk_widget_init_template (GTK_WIDGET (self));

  self->doc = pl_document_new ();
  pl_gl_view_set_document (self->gl_view, self->doc);
  pl_catalog_panel_set_document (self->catalog_panel, self->doc);
  g_signal_connect_object (self->doc, "changed", G_CALLBACK (on_document_changed), self, 0);
  g_signal_connect_object (self->doc, "notify::dirty", G_CALLBACK (on_document_notify), self, 0);
  g_signal_connect_object (self->doc, "notify::can-undo", G_CALLBACK (on_document_notify), self, 0);
  g_signal_connect_object (self->doc, "notify::title", G_CALLBACK (on_document_notify), self, 0);
  g_signal_connect_object (self->gl_view, "notify::playing", G_CALLBACK (on_playing_notify), self, 0);
  g_signal_connect_object (self->method_dropdown, "notify::selected", G_CALLBACK (on_method_selected), self, 0);
  gtk_drop_down_set_selected (self->method_dropdown, method_row (self->method));

  self->settings = pl_settings_new ();
  gtk_window_set_default_size (GTK_WINDOW (self), g_settings_get_int (self->settings, "window-width"),
                               g_settings_get_int (self->settings, "window-height"));
  if (g_settings_get_boolean (self->settings, "window-maximized"))
    gtk_window_maximize (GTK_WINDOW (self));
  g_settings_bind (self->settings, "method", self, "method", G_SETTINGS_BIND_DEFAULT);
  g_settings_bind (self->settings, "side-panel-visible", self, "side-panel-visible", G_SETTINGS_BIND_DEFAULT);
  g_signal_connect_object (self->side_stack, "notify::visible-child-name", G_CALLBACK (on_side_page_notify), self, 0);
  g_settings_bind (self->settings, "side-page", self, "side-page", G_SETTINGS_BIND_DEFAULT);
  _pl_window_init_plan_width (self);
  g_signal_connect_object (self->settings, "changed::lighting", G_CALLBACK (on_settings_changed), self, 0);
  g_signal_connect_object (self->settings, "changed::illumination-textures", G_CALLBACK (on_settings_changed), self, 0);
  g_signal_connect_object (self->settings, "changed::autosave-interval", G_CALLBACK (on_settings_changed), self, 0);
  apply_render_settings (self);
  g_signal_connect (self, "map", G_CALLBACK (on_map), NULL);

  /* The plan view, the statistics panel and teaching mode fill their slots
   * (pl-plan-view.c, pl-stats-panel.c, pl-teaching-panel.c). */
  PlPlanView *plan = pl_plan_view_attach (self);
  pl_stats_panel_attach (self);
  pl_teaching_panel_attach (self, plan);

  _pl_window_init_files (self);
  update_undo (self);
  update_pvs (self);
  on_playing_notify (NULL, NULL, self);
}

PlWindow *
pl_window_new (GtkApplication *app)
{
  return g_object_new (PL_TYPE_WINDOW, "application", app, NULL);
}

void
pl_window_set_benchmark_mode (PlWindow *self, gboolean benchmark)
{
  self->benchmark = !!benchmark;
  pl_document_set_autosave_interval (self->doc, benchmark ? 0 : g_settings_get_uint (self->settings,
                                                                                     "autosave-interval"));
}

gboolean pl_window_get_benchmark_mode (PlWindow *self) { return self->benchmark; }
PlDocument *pl_window_get_document (PlWindow *self) { return self->doc; }
PlGlView *pl_window_get_gl_view (PlWindow *self) { return self->gl_view; }
const char *pl_window_get_last_error (PlWindow *self) { return self->last_error; }

GtkBox *
pl_window_get_slot (PlWindow *self, const char *name)
{
  if (g_strcmp0 (name, "plan_view_slot") == 0)
    return self->plan_view_slot;
  if (g_strcmp0 (name, "stats_slot") == 0)
    return self->stats_slot;
  if (g_strcmp0 (name, "teaching_slot") == 0)
    return self->teaching_slot;
  return NULL;
}
