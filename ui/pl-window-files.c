/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-window-files.c: opening and saving, the unsaved-changes question,
 * dropped files and recent files. */
#define G_LOG_DOMAIN "pl-window"
#include "config.h"

#include <glib/gi18n.h>

#include "pl-window-private.h"

/* ---- opening and saving ---- */

static void
remember_file (PlWindow *self, GFile *file)
{
  if (self->benchmark)
    return;   /* a measurement is no use of the file */
  g_autofree char *uri = g_file_get_uri (file);
  g_autofree char *path = g_file_get_path (file);
  gtk_recent_manager_add_item (gtk_recent_manager_get_default (), uri);
  g_settings_set_string (self->settings, "last-file", path ? path : "");
}

static gboolean
do_open (PlWindow *self, GFile *file)
{
  g_autoptr (GError) error = NULL;
  if (!pl_document_load (self->doc, file, &error))
    {
      _pl_window_show_error (self, _("Could Not Open the Scene"), error->message);
      return FALSE;
    }
  remember_file (self, file);
  return TRUE;
}

typedef enum { AFTER_NOTHING, AFTER_CLOSE, AFTER_OPEN_FILE, AFTER_OPEN_DIALOG } AfterKind;

typedef struct {
  AfterKind kind;
  GFile    *file;
} After;

static After *
after_new (AfterKind kind, GFile *file)
{
  After *a = g_new0 (After, 1);
  a->kind = kind;
  a->file = file ? g_object_ref (file) : NULL;
  return a;
}

static void
after_free (gpointer data)
{
  After *a = data;
  if (a == NULL)
    return;
  g_clear_object (&a->file);
  g_free (a);
}

static void show_open_dialog (PlWindow *self);
static void show_save_dialog (PlWindow *self, After *after);

static void
run_after (PlWindow *self, const After *a)
{
  switch (a ? a->kind : AFTER_NOTHING)
    {
    case AFTER_CLOSE:
      self->close_confirmed = TRUE;
      gtk_window_close (GTK_WINDOW (self));
      break;
    case AFTER_OPEN_FILE:
      do_open (self, a->file);
      break;
    case AFTER_OPEN_DIALOG:
      show_open_dialog (self);
      break;
    case AFTER_NOTHING:
      break;
    }
}

/* Saves to `file` (NULL: the document's own); TRUE on success. */
static gboolean
do_save (PlWindow *self, GFile *file)
{
  g_autoptr (GError) error = NULL;
  if (!pl_document_save (self->doc, file, &error))
    {
      _pl_window_show_error (self, _("Could Not Save the Scene"), error->message);
      return FALSE;
    }
  remember_file (self, pl_document_get_file (self->doc));
  g_autofree char *msg = g_strdup_printf (_("Saved “%s”"), pl_document_get_title (self->doc));
  _pl_window_show_message (self, msg);
  return TRUE;
}

static void
on_unsaved_response (PlWindow *self, const char *response, gpointer data)
{
  After *a = data;
  if (g_strcmp0 (response, "discard") == 0)
    {
      pl_document_discard_recovery ();
      run_after (self, a);
    }
  else if (g_strcmp0 (response, "save") == 0)
    {
      if (pl_document_get_file (self->doc) == NULL)
        show_save_dialog (self, after_new (a->kind, a->file));
      else if (do_save (self, NULL))
        run_after (self, a);
    }
}

/* Runs `kind` at once when there is nothing to lose, else after asking. */
static void
ask_then (PlWindow *self, AfterKind kind, GFile *file)
{
  After *a = after_new (kind, file);
  if (!pl_document_get_dirty (self->doc))
    {
      run_after (self, a);
      after_free (a);
      return;
    }
  g_autofree char *heading = g_strdup_printf (_("Save Changes to “%s”?"), pl_document_get_title (self->doc));
  const char *body = kind == AFTER_CLOSE
    ? _("The scene has unsaved changes. If you close without saving, they are lost.")
    : _("The scene has unsaved changes. If you open another scene without saving, they are lost.");
  const char *buttons[] = {
    "cancel", _("_Cancel"), "",
    "discard", _("_Discard"), "destructive-action",
    "save", _("_Save"), "suggested-action",
    NULL
  };
  _pl_window_ask (self, heading, body, buttons, on_unsaved_response, a, after_free);
}

gboolean
_pl_window_close_request (GtkWindow *window)
{
  PlWindow *self = PL_WINDOW (window);
  if (self->close_confirmed)
    return TRUE;
  if (pl_document_get_dirty (self->doc))
    {
      ask_then (self, AFTER_CLOSE, NULL);
      return FALSE;
    }
  /* Nothing unsaved: a recovery file would only be offered back for nothing. */
  pl_document_discard_recovery ();
  return TRUE;
}

static void
add_scene_filter (GtkFileChooser *chooser)
{
  GtkFileFilter *filter = gtk_file_filter_new ();
  gtk_file_filter_set_name (filter, _("Portolan scenes"));
  gtk_file_filter_add_pattern (filter, "*.json");
  gtk_file_filter_add_mime_type (filter, "application/json");
  gtk_file_chooser_add_filter (chooser, filter);
  g_object_unref (filter);
}

static void
on_open_response (GtkNativeDialog *native, int response, gpointer data)
{
  PlWindow *self = data;
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (native));
      do_open (self, file);
    }
  g_clear_object (&self->chooser);
}

static void
show_open_dialog (PlWindow *self)
{
  if (self->chooser != NULL)
    return;
  self->chooser = gtk_file_chooser_native_new (_("Open Scene"), GTK_WINDOW (self), GTK_FILE_CHOOSER_ACTION_OPEN,
                                               _("_Open"), _("_Cancel"));
  add_scene_filter (GTK_FILE_CHOOSER (self->chooser));
  GFile *file = pl_document_get_file (self->doc);
  g_autoptr (GFile) folder = file ? g_file_get_parent (file) : NULL;
  if (folder)
    gtk_file_chooser_set_current_folder (GTK_FILE_CHOOSER (self->chooser), folder, NULL);
  g_signal_connect (self->chooser, "response", G_CALLBACK (on_open_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (self->chooser));
}

static void
on_save_response (GtkNativeDialog *native, int response, gpointer data)
{
  PlWindow *self = data;
  After *a = g_object_steal_data (G_OBJECT (native), "after");
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (native));
      if (do_save (self, file))
        run_after (self, a);
    }
  after_free (a);
  g_clear_object (&self->chooser);
}

static void
show_save_dialog (PlWindow *self, After *after)
{
  if (self->chooser != NULL)
    {
      after_free (after);
      return;
    }
  self->chooser = gtk_file_chooser_native_new (_("Save Scene"), GTK_WINDOW (self), GTK_FILE_CHOOSER_ACTION_SAVE,
                                               _("_Save"), _("_Cancel"));
  GtkFileChooser *chooser = GTK_FILE_CHOOSER (self->chooser);
  add_scene_filter (chooser);
  GFile *file = pl_document_get_file (self->doc);
  g_autoptr (GFile) folder = file ? g_file_get_parent (file) : NULL;
  if (folder)
    gtk_file_chooser_set_current_folder (chooser, folder, NULL);
  g_autofree char *name = file ? g_file_get_basename (file) : g_strdup (_("Untitled.json"));
  gtk_file_chooser_set_current_name (chooser, name);
  g_object_set_data (G_OBJECT (self->chooser), "after", after);
  g_signal_connect (self->chooser, "response", G_CALLBACK (on_save_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (self->chooser));
}

void
pl_window_open (PlWindow *self, GFile *file)
{
  ask_then (self, AFTER_OPEN_FILE, file);
}

void
pl_window_open_default (PlWindow *self)
{
  g_autofree char *installed = g_build_filename (PL_DATADIR, "scenes", "department.json", NULL);
  g_autofree char *source = g_build_filename (PL_SOURCE_DIR, "resources", "scenes", "department.json", NULL);
  const char *path = g_file_test (installed, G_FILE_TEST_IS_REGULAR) ? installed : source;
  g_autoptr (GFile) file = g_file_new_for_path (path);
  pl_window_open (self, file);
}

/* ---- actions ---- */

static void
open_action (GtkWidget *widget, const char *name, GVariant *param)
{
  ask_then (PL_WINDOW (widget), AFTER_OPEN_DIALOG, NULL);
}

static void
open_file_action (GtkWidget *widget, const char *name, GVariant *param)
{
  g_autoptr (GFile) file = g_file_new_for_commandline_arg (g_variant_get_string (param, NULL));
  pl_window_open (PL_WINDOW (widget), file);
}

static void
save_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  if (pl_document_get_scene (self->doc) == NULL)
    return;
  if (pl_document_get_file (self->doc) == NULL)
    show_save_dialog (self, NULL);
  else
    do_save (self, NULL);
}

static void
save_as_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  if (pl_document_get_scene (self->doc) != NULL)
    show_save_dialog (self, NULL);
}

static void
save_file_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlWindow *self = PL_WINDOW (widget);
  g_autoptr (GFile) file = g_file_new_for_commandline_arg (g_variant_get_string (param, NULL));
  if (pl_document_get_scene (self->doc) != NULL)
    do_save (self, file);
}

/* ---- drops and recent files ---- */

static gboolean
on_drop (GtkDropTarget *target, const GValue *value, double x, double y, gpointer data)
{
  PlWindow *self = data;
  if (!G_VALUE_HOLDS (value, G_TYPE_FILE))
    return FALSE;
  pl_window_open (self, g_value_get_object (value));
  return TRUE;
}

static int
cmp_recent (gconstpointer a, gconstpointer b)
{
  GDateTime *ta = gtk_recent_info_get_modified ((GtkRecentInfo *) a);
  GDateTime *tb = gtk_recent_info_get_modified ((GtkRecentInfo *) b);
  return -g_date_time_compare (ta, tb);
}

static void
update_recent (PlWindow *self)
{
  GtkRecentManager *rm = gtk_recent_manager_get_default ();
  GList *items = gtk_recent_manager_get_items (rm), *mine = NULL;
  for (GList *l = items; l != NULL; l = l->next)
    {
      GtkRecentInfo *info = l->data;
      const char *uri = gtk_recent_info_get_uri (info);
      if (g_str_has_suffix (uri, ".json") && gtk_recent_info_has_application (info, g_get_application_name ()) &&
          gtk_recent_info_is_local (info) && gtk_recent_info_exists (info))
        mine = g_list_prepend (mine, info);
    }
  mine = g_list_sort (mine, cmp_recent);
  g_menu_remove_all (self->recent_menu);
  guint n = 0;
  for (GList *l = mine; l != NULL && n < 8; l = l->next, n++)
    {
      GtkRecentInfo *info = l->data;
      g_autoptr (GMenuItem) item = g_menu_item_new (gtk_recent_info_get_display_name (info), NULL);
      g_menu_item_set_action_and_target_value (item, "win.open-file",
                                               g_variant_new_string (gtk_recent_info_get_uri (info)));
      g_menu_append_item (self->recent_menu, item);
    }
  if (n == 0)
    g_menu_append (self->recent_menu, _("No Recent Scenes"), "win.no-recent");
  g_list_free (mine);
  g_list_free_full (items, (GDestroyNotify) gtk_recent_info_unref);
}

static void
on_recent_changed (GtkRecentManager *rm, gpointer data)
{
  update_recent (PL_WINDOW (data));
}

void
_pl_window_class_init_files (GtkWidgetClass *widget_class)
{
  gtk_widget_class_install_action (widget_class, "win.open", NULL, open_action);
  gtk_widget_class_install_action (widget_class, "win.open-file", "s", open_file_action);
  gtk_widget_class_install_action (widget_class, "win.save", NULL, save_action);
  gtk_widget_class_install_action (widget_class, "win.save-as", NULL, save_as_action);
  gtk_widget_class_install_action (widget_class, "win.save-file", "s", save_file_action);
  /* Never enabled: the placeholder of an empty recent menu. */
  gtk_widget_class_install_action (widget_class, "win.no-recent", NULL, NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_o, GDK_CONTROL_MASK, "win.open", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_s, GDK_CONTROL_MASK, "win.save", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_s, GDK_CONTROL_MASK | GDK_SHIFT_MASK, "win.save-as", NULL);
  gtk_widget_class_add_binding_action (widget_class, GDK_KEY_S, GDK_CONTROL_MASK | GDK_SHIFT_MASK, "win.save-as", NULL);
}

void
_pl_window_init_files (PlWindow *self)
{
  gtk_widget_action_set_enabled (GTK_WIDGET (self), "win.no-recent", FALSE);
  GtkDropTarget *target = gtk_drop_target_new (G_TYPE_FILE, GDK_ACTION_COPY);
  g_signal_connect (target, "drop", G_CALLBACK (on_drop), self);
  gtk_widget_add_controller (GTK_WIDGET (self), GTK_EVENT_CONTROLLER (target));

  GtkRecentManager *rm = gtk_recent_manager_get_default ();
  self->recent_changed_id = g_signal_connect (rm, "changed", G_CALLBACK (on_recent_changed), self);
  update_recent (self);
}

void
_pl_window_dispose_files (PlWindow *self)
{
  g_clear_signal_handler (&self->recent_changed_id, gtk_recent_manager_get_default ());
  if (self->chooser)
    gtk_native_dialog_destroy (GTK_NATIVE_DIALOG (self->chooser));
  g_clear_object (&self->chooser);
  _pl_window_dispose_dialogs (self);
}
