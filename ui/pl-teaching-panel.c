/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-teaching-panel.c: teaching mode's state (the recorded frame, the
 * current step), its actions and its widgets. The recursion tree and the
 * words for each step are in pl-teaching-steps.c. */
#define G_LOG_DOMAIN "pl-teaching-panel"
#include "config.h"

#include <math.h>
#include <glib/gi18n.h>

#include "pl-teaching-panel-private.h"
#include "pl-follow.h"

G_DEFINE_FINAL_TYPE (PlTeachingPanel, pl_teaching_panel, GTK_TYPE_WIDGET)

/* ---- state ---- */

static void
update_actions (PlTeachingPanel *self)
{
  if (self->window == NULL)
    return;
  guint n = self->captured ? pl_dv_trace_n_steps (self->trace) : 0;
  const struct { const char *name; gboolean enabled; } states[] = {
    { "trace-capture", self->doc && pl_document_get_scene (self->doc) != NULL },
    { "trace-next", self->captured && self->step >= 0 && (guint) self->step + 1 < n },
    { "trace-prev", self->captured && self->step > 0 },
    { "trace-release", self->captured },
  };
  for (guint i = 0; i < G_N_ELEMENTS (states); i++)
    {
      GAction *a = g_action_map_lookup_action (G_ACTION_MAP (self->window), states[i].name);
      if (a)
        g_simple_action_set_enabled (G_SIMPLE_ACTION (a), states[i].enabled);
    }
}

static void
show_step (PlTeachingPanel *self)
{
  guint n = self->captured ? pl_dv_trace_n_steps (self->trace) : 0;
  g_clear_pointer (&self->description, g_free);
  if (!self->captured || n == 0)
    {
      gtk_label_set_label (GTK_LABEL (self->position_label), "");
      gtk_widget_set_visible (self->position_label, FALSE);
      self->description = g_strdup (_("Capture a frame to step through how dynamic visibility finds what it draws: "
                                      "from the eye's cell through one portal after another, the view wedge "
                                      "narrowing at each."));
    }
  else
    {
      g_autofree char *pos = g_strdup_printf (_("Step %d of %u"), self->step + 1, n);
      gtk_label_set_label (GTK_LABEL (self->position_label), pos);
      gtk_widget_set_visible (self->position_label, TRUE);
      self->description = _pl_teaching_step_description (self, (guint) self->step);
      guint row = _pl_teaching_row_position (self, (guint) self->step);
      if (row != GTK_INVALID_LIST_POSITION && gtk_single_selection_get_selected (self->selection) != row)
        {
          self->selecting = TRUE;
          gtk_single_selection_set_selected (self->selection, row);
          self->selecting = FALSE;
          gtk_widget_activate_action (self->list, "list.scroll-to-item", "u", row);
        }
    }
  gtk_label_set_label (GTK_LABEL (self->description_label), self->description);
  if (self->plan)
    pl_plan_view_show_trace (self->plan, self->captured ? self->trace : NULL, &self->view, &self->set,
                             self->captured ? self->step : -1);
  update_actions (self);
}

/* Runs DV with its trace on the recorded view. */
static gboolean
record (PlTeachingPanel *self)
{
  PlCuller *culler = self->doc ? pl_document_get_culler (self->doc) : NULL;
  if (culler == NULL || !pl_culler_run (culler, self->method, &self->view, &self->set, self->trace) ||
      pl_dv_trace_n_steps (self->trace) == 0)
    return FALSE;
  return TRUE;
}

gboolean
pl_teaching_panel_capture (PlTeachingPanel *self)
{
  if (self->gl_view == NULL || self->doc == NULL || pl_document_get_scene (self->doc) == NULL)
    return FALSE;
  pl_gl_view_get_view (self->gl_view, &self->view);
  self->captured = record (self);
  self->step = self->captured ? 0 : -1;
  _pl_teaching_rebuild_tree (self);
  show_step (self);
  return self->captured;
}

void
pl_teaching_panel_release (PlTeachingPanel *self)
{
  self->captured = FALSE;
  self->step = -1;
  _pl_teaching_rebuild_tree (self);
  show_step (self);
}

void
pl_teaching_panel_set_step (PlTeachingPanel *self, guint step)
{
  if (!self->captured || step >= pl_dv_trace_n_steps (self->trace))
    return;
  self->step = (gint) step;
  show_step (self);
}

gboolean
pl_teaching_panel_next (PlTeachingPanel *self)
{
  if (!self->captured || self->step < 0 || (guint) self->step + 1 >= pl_dv_trace_n_steps (self->trace))
    return FALSE;
  pl_teaching_panel_set_step (self, (guint) self->step + 1);
  return TRUE;
}

gboolean
pl_teaching_panel_previous (PlTeachingPanel *self)
{
  if (!self->captured || self->step <= 0)
    return FALSE;
  pl_teaching_panel_set_step (self, (guint) self->step - 1);
  return TRUE;
}

gint pl_teaching_panel_get_step (PlTeachingPanel *self) { return self->captured ? self->step : -1; }
const PlDvTrace *pl_teaching_panel_get_trace (PlTeachingPanel *self) { return self->captured ? self->trace : NULL; }
const char *pl_teaching_panel_get_description (PlTeachingPanel *self) { return self->description; }

void
pl_teaching_panel_set_method (PlTeachingPanel *self, const char *name)
{
  PlCullMethod m;
  if (name == NULL || !pl_cull_method_from_name (name, &m))
    return;
  self->method = m == PL_CULL_DV_POLYGON ? PL_CULL_DV_POLYGON : PL_CULL_DV_OBJECT;
}

static void
on_selected (GtkSingleSelection *selection, GParamSpec *pspec, gpointer data)
{
  PlTeachingPanel *self = data;
  if (self->selecting)
    return;
  GtkTreeListRow *row = gtk_single_selection_get_selected_item (selection);
  if (row == NULL)
    return;
  g_autoptr (GObject) item = gtk_tree_list_row_get_item (row);
  guint step = _pl_trace_row_get_step (item);
  if ((gint) step != self->step)
    pl_teaching_panel_set_step (self, step);
}

/* ---- document ---- */

/* An edit re-records the same frame, so the steps show its effect; a new
 * scene ends the recording. */
static void
on_document_changed (PlDocument *doc, guint flags, gpointer changes, gpointer data)
{
  PlTeachingPanel *self = data;
  if (!self->captured)
    {
      update_actions (self);
      return;
    }
  if ((flags & PL_DOCUMENT_SCENE) || !(flags & (PL_DOCUMENT_MODEL | PL_DOCUMENT_OBJECTS | PL_DOCUMENT_DOORS)))
    {
      if (flags & PL_DOCUMENT_SCENE)
        pl_teaching_panel_release (self);
      return;
    }
  gint step = self->step;
  self->captured = record (self);
  self->step = self->captured ? MIN (step, (gint) pl_dv_trace_n_steps (self->trace) - 1) : -1;
  _pl_teaching_rebuild_tree (self);
  show_step (self);
}

void
pl_teaching_panel_set_document (PlTeachingPanel *self, PlDocument *doc)
{
  if (pl_follow (self, (gpointer *) &self->doc, doc, "changed", G_CALLBACK (on_document_changed), NULL))
    pl_teaching_panel_release (self);
}

void
pl_teaching_panel_set_gl_view (PlTeachingPanel *self, PlGlView *gl_view)
{
  g_set_object (&self->gl_view, gl_view);
}

void
pl_teaching_panel_set_plan_view (PlTeachingPanel *self, PlPlanView *plan)
{
  if (self->plan && self->plan != plan)
    pl_plan_view_show_trace (self->plan, NULL, NULL, NULL, -1);
  g_set_object (&self->plan, plan);
  show_step (self);
}

/* ---- building ---- */

static GtkWidget *
button (const char *icon, const char *label, const char *action, const char *tooltip)
{
  GtkWidget *b = label ? gtk_button_new_with_mnemonic (label) : gtk_button_new_from_icon_name (icon);
  gtk_actionable_set_action_name (GTK_ACTIONABLE (b), action);
  gtk_widget_set_tooltip_text (b, tooltip);
  if (label == NULL)
    gtk_accessible_update_property (GTK_ACCESSIBLE (b), GTK_ACCESSIBLE_PROPERTY_LABEL, tooltip, -1);
  return b;
}

/* The panel fills its page of the side panel: a heading, the buttons, the
 * current step in words, and the recursion tree taking the rest. */
static void
build (PlTeachingPanel *self)
{
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 6);
  gtk_widget_set_parent (box, GTK_WIDGET (self));
  GtkWidget *title = gtk_label_new (_("Dynamic Visibility, Step by Step"));
  gtk_widget_add_css_class (title, "heading");
  gtk_label_set_xalign (GTK_LABEL (title), 0);
  gtk_label_set_wrap (GTK_LABEL (title), TRUE);
  gtk_box_append (GTK_BOX (box), title);

  /* Capture and Done on the left, the steps on the right; where the
   * steps are goes on its own line, so the row keeps its width. */
  GtkWidget *row = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_box_append (GTK_BOX (row), button (NULL, _("C_apture"), "win.trace-capture",
                                         _("Record the current frame's dynamic visibility to step through it (Ctrl+T)")));
  gtk_box_append (GTK_BOX (row), button (NULL, _("_Done"), "win.trace-release", _("Show the live frame again")));
  GtkWidget *nav = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 0);
  gtk_widget_add_css_class (nav, "linked");
  gtk_widget_set_hexpand (nav, TRUE);
  gtk_widget_set_halign (nav, GTK_ALIGN_END);
  gtk_box_append (GTK_BOX (nav), button ("go-previous-symbolic", NULL, "win.trace-prev", _("Previous step (Alt+Left)")));
  gtk_box_append (GTK_BOX (nav), button ("go-next-symbolic", NULL, "win.trace-next", _("Next step (Alt+Right)")));
  gtk_box_append (GTK_BOX (row), nav);
  gtk_box_append (GTK_BOX (box), row);

  self->position_label = gtk_label_new ("");
  gtk_widget_add_css_class (self->position_label, "dim-label");
  gtk_widget_add_css_class (self->position_label, "caption-heading");
  gtk_label_set_xalign (GTK_LABEL (self->position_label), 0);
  gtk_widget_set_margin_top (self->position_label, 6);
  gtk_box_append (GTK_BOX (box), self->position_label);
  self->description_label = gtk_label_new ("");
  gtk_label_set_wrap (GTK_LABEL (self->description_label), TRUE);
  gtk_label_set_xalign (GTK_LABEL (self->description_label), 0);
  gtk_label_set_max_width_chars (GTK_LABEL (self->description_label), 40);
  gtk_widget_set_margin_bottom (self->description_label, 6);
  gtk_box_append (GTK_BOX (box), self->description_label);

  self->selection = gtk_single_selection_new (NULL);
  gtk_single_selection_set_autoselect (self->selection, FALSE);
  gtk_single_selection_set_can_unselect (self->selection, TRUE);
  g_signal_connect_object (self->selection, "notify::selected", G_CALLBACK (on_selected), self, 0);
  GtkListItemFactory *factory = gtk_signal_list_item_factory_new ();
  g_signal_connect (factory, "setup", G_CALLBACK (_pl_teaching_setup_row), self);
  g_signal_connect (factory, "bind", G_CALLBACK (_pl_teaching_bind_row), self);
  self->list = gtk_list_view_new (GTK_SELECTION_MODEL (g_object_ref (self->selection)), factory);
  gtk_accessible_update_property (GTK_ACCESSIBLE (self->list), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                  _("Recursion steps"), -1);
  GtkWidget *scroll = gtk_scrolled_window_new ();
  gtk_scrolled_window_set_policy (GTK_SCROLLED_WINDOW (scroll), GTK_POLICY_NEVER, GTK_POLICY_AUTOMATIC);
  gtk_scrolled_window_set_min_content_height (GTK_SCROLLED_WINDOW (scroll), 160);
  gtk_scrolled_window_set_has_frame (GTK_SCROLLED_WINDOW (scroll), TRUE);
  gtk_widget_set_vexpand (scroll, TRUE);
  gtk_scrolled_window_set_child (GTK_SCROLLED_WINDOW (scroll), self->list);
  gtk_box_append (GTK_BOX (box), scroll);
}

/* ---- actions ---- */

/* Capturing shows the teaching page, wherever the key was pressed. */
static void
capture_action (GSimpleAction *a, GVariant *p, gpointer data)
{
  PlTeachingPanel *self = data;
  if (self->window)
    gtk_widget_activate_action (GTK_WIDGET (self->window), "win.show-page", "s", "teaching");
  pl_teaching_panel_capture (self);
}

static void next_action (GSimpleAction *a, GVariant *p, gpointer data) { pl_teaching_panel_next (data); }
static void prev_action (GSimpleAction *a, GVariant *p, gpointer data) { pl_teaching_panel_previous (data); }
static void release_action (GSimpleAction *a, GVariant *p, gpointer data) { pl_teaching_panel_release (data); }

static const GActionEntry trace_entries[] = {
  { "trace-capture", capture_action, NULL, NULL, NULL },
  { "trace-next", next_action, NULL, NULL, NULL },
  { "trace-prev", prev_action, NULL, NULL, NULL },
  { "trace-release", release_action, NULL, NULL, NULL },
};

/* ---- object ---- */

static void
pl_teaching_panel_dispose (GObject *object)
{
  PlTeachingPanel *self = PL_TEACHING_PANEL (object);
  if (self->window)
    for (guint i = 0; i < G_N_ELEMENTS (trace_entries); i++)
      g_action_map_remove_action (G_ACTION_MAP (self->window), trace_entries[i].name);
  g_clear_weak_pointer (&self->window);
  if (self->doc)
    g_signal_handlers_disconnect_by_data (self->doc, self);
  if (self->plan)
    pl_plan_view_show_trace (self->plan, NULL, NULL, NULL, -1);
  g_clear_object (&self->doc);
  g_clear_object (&self->gl_view);
  g_clear_object (&self->plan);
  GtkWidget *child;
  while ((child = gtk_widget_get_first_child (GTK_WIDGET (self))) != NULL)
    gtk_widget_unparent (child);
  g_clear_object (&self->tree);
  g_clear_object (&self->selection);
  G_OBJECT_CLASS (pl_teaching_panel_parent_class)->dispose (object);
}

static void
pl_teaching_panel_finalize (GObject *object)
{
  PlTeachingPanel *self = PL_TEACHING_PANEL (object);
  pl_visible_set_clear (&self->set);
  pl_dv_trace_free (self->trace);
  g_free (self->child_start);
  g_free (self->children);
  g_free (self->roots);
  g_free (self->description);
  G_OBJECT_CLASS (pl_teaching_panel_parent_class)->finalize (object);
}

static void
pl_teaching_panel_class_init (PlTeachingPanelClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  object_class->dispose = pl_teaching_panel_dispose;
  object_class->finalize = pl_teaching_panel_finalize;
  gtk_widget_class_set_layout_manager_type (widget_class, GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (widget_class, "plteachingpanel");
}

static void
pl_teaching_panel_init (PlTeachingPanel *self)
{
  self->trace = pl_dv_trace_new ();
  self->method = PL_CULL_DV_OBJECT;
  self->step = -1;
  /* The recursion tree takes the height of the page. */
  gtk_widget_set_vexpand (GTK_WIDGET (self), TRUE);
  build (self);
  _pl_teaching_rebuild_tree (self);
  show_step (self);
}

GtkWidget *
pl_teaching_panel_new (void)
{
  return g_object_new (PL_TYPE_TEACHING_PANEL, NULL);
}

static void
on_method_notify (GObject *window, GParamSpec *pspec, gpointer data)
{
  g_autofree char *method = NULL;
  g_object_get (window, "method", &method, NULL);
  pl_teaching_panel_set_method (PL_TEACHING_PANEL (data), method);
}

PlTeachingPanel *
pl_teaching_panel_attach (PlWindow *window, PlPlanView *plan)
{
  PlTeachingPanel *self = PL_TEACHING_PANEL (pl_teaching_panel_new ());
  g_set_weak_pointer (&self->window, GTK_WINDOW (window));
  g_action_map_add_action_entries (G_ACTION_MAP (window), trace_entries, G_N_ELEMENTS (trace_entries), self);
  /* Ctrl+T, Alt+Right and Alt+Left are the window's (pl-window.c): they
   * work whichever page of the side panel is shown. */
  g_signal_connect_object (window, "notify::method", G_CALLBACK (on_method_notify), self, 0);
  on_method_notify (G_OBJECT (window), NULL, self);
  pl_teaching_panel_set_document (self, pl_window_get_document (window));
  pl_teaching_panel_set_gl_view (self, pl_window_get_gl_view (window));
  pl_teaching_panel_set_plan_view (self, plan);
  GtkBox *slot = pl_window_get_slot (window, "teaching_slot");
  gtk_box_append (slot, GTK_WIDGET (self));
  gtk_widget_set_visible (GTK_WIDGET (slot), TRUE);
  return self;
}
