/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-preferences"
#include "config.h"

#include <glib/gi18n.h>

#include "pl-preferences.h"
#include "pl-application.h"

struct _PlPreferences {
  GtkWindow  parent_instance;
  GtkWidget *method_dropdown;
  GtkWidget *lighting_dropdown;
  GtkWidget *illumination_switch;
  GtkWidget *side_panel_switch;
  GtkWidget *autosave_spin;
  GtkWidget *window_drawing_dropdown;
  GSettings *settings;
};

G_DEFINE_FINAL_TYPE (PlPreferences, pl_preferences, GTK_TYPE_WINDOW)

/* Rows of the drop-downs, in the order of the .ui, as settings values. */
static const char *const method_values[] = { "none", "vfc-box", "vfc-circle", "pvs+vfc", "dv-object", "dv-polygon", NULL };
static const char *const lighting_values[] = { "shader", "software", NULL };
static const char *const window_drawing_values[] = { "automatic", "gl", "software", NULL };

/* A string setting to the row of a drop-down; `data` is the row values. */
static gboolean
string_to_row (GValue *value, GVariant *variant, gpointer data)
{
  const char *const *values = data;
  const char *s = g_variant_get_string (variant, NULL);
  for (guint i = 0; values[i] != NULL; i++)
    if (g_strcmp0 (s, values[i]) == 0)
      {
        g_value_set_uint (value, i);
        return TRUE;
      }
  return FALSE;
}

static GVariant *
row_to_string (const GValue *value, const GVariantType *type, gpointer data)
{
  const char *const *values = data;
  guint row = g_value_get_uint (value);
  if (row >= g_strv_length ((char **) values))
    return NULL;
  return g_variant_new_string (values[row]);
}

static void
pl_preferences_dispose (GObject *object)
{
  PlPreferences *self = PL_PREFERENCES (object);
  g_clear_object (&self->settings);
  G_OBJECT_CLASS (pl_preferences_parent_class)->dispose (object);
}

static void
pl_preferences_class_init (PlPreferencesClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  object_class->dispose = pl_preferences_dispose;
  gtk_widget_class_set_template_from_resource (widget_class, "/org/portolan/Portolan/ui/pl-preferences.ui");
  gtk_widget_class_bind_template_child (widget_class, PlPreferences, method_dropdown);
  gtk_widget_class_bind_template_child (widget_class, PlPreferences, lighting_dropdown);
  gtk_widget_class_bind_template_child (widget_class, PlPreferences, illumination_switch);
  gtk_widget_class_bind_template_child (widget_class, PlPreferences, side_panel_switch);
  gtk_widget_class_bind_template_child (widget_class, PlPreferences, autosave_spin);
  gtk_widget_class_bind_template_child (widget_class, PlPreferences, window_drawing_dropdown);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_Escape, 0, "window.close", NULL);
}

static void
pl_preferences_init (PlPreferences *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  self->settings = pl_settings_new ();
  g_settings_bind_with_mapping (self->settings, "method", self->method_dropdown, "selected",
                                G_SETTINGS_BIND_DEFAULT, string_to_row, row_to_string,
                                (gpointer) method_values, NULL);
  g_settings_bind_with_mapping (self->settings, "lighting", self->lighting_dropdown, "selected",
                                G_SETTINGS_BIND_DEFAULT, string_to_row, row_to_string,
                                (gpointer) lighting_values, NULL);
  g_settings_bind (self->settings, "illumination-textures", self->illumination_switch, "active",
                   G_SETTINGS_BIND_DEFAULT);
  g_settings_bind (self->settings, "side-panel-visible", self->side_panel_switch, "active", G_SETTINGS_BIND_DEFAULT);
  g_settings_bind (self->settings, "autosave-interval", self->autosave_spin, "value", G_SETTINGS_BIND_DEFAULT);
  /* Read once at start-up (pl-window-drawing.c): GTK picks a window's
   * renderer when it first realizes it. */
  g_settings_bind_with_mapping (self->settings, "window-drawing", self->window_drawing_dropdown, "selected",
                                G_SETTINGS_BIND_DEFAULT, string_to_row, row_to_string,
                                (gpointer) window_drawing_values, NULL);
}

GtkWidget *
pl_preferences_new (void)
{
  return g_object_new (PL_TYPE_PREFERENCES, NULL);
}
