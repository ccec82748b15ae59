/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-window-dialogs.c: the window's modal questions, one after the other
 * (plain GtkWindows: GTK 4.8 has no alert dialog), errors, and the offer
 * of a recovery file. */
#define G_LOG_DOMAIN "pl-window"
#include "config.h"

#include <glib/gi18n.h>

#include "pl-window-private.h"

typedef struct {
  char          *heading;
  char          *body;
  GStrv          buttons;      /* response, label, style class ("" for none), ... */
  PlDialogResponse callback;
  gpointer       data;
  GDestroyNotify destroy;
} DialogSpec;

static GQuark
dialog_queue_quark (void)
{
  return g_quark_from_static_string ("pl-window-dialog-queue");
}

static void
dialog_spec_free (DialogSpec *spec)
{
  if (spec->destroy)
    spec->destroy (spec->data);
  g_free (spec->heading);
  g_free (spec->body);
  g_strfreev (spec->buttons);
  g_free (spec);
}

static void present_next_dialog (PlWindow *self);

static void
dialog_respond (PlWindow *self, const char *response)
{
  GtkWindow *dialog = self->dialog;
  if (dialog == NULL)
    return;
  DialogSpec *spec = g_object_steal_data (G_OBJECT (dialog), "spec");
  self->dialog = NULL;
  gtk_window_destroy (dialog);
  if (spec->callback)
    spec->callback (self, response, spec->data);
  dialog_spec_free (spec);
  present_next_dialog (self);
}

static void
on_dialog_button (GtkButton *button, gpointer data)
{
  PlWindow *self = data;
  dialog_respond (self, g_object_get_data (G_OBJECT (button), "response"));
}

/* Closing the dialog (Escape, the window manager) answers "cancel" when
 * there is such a button, else the first button. */
static gboolean
on_dialog_close_request (GtkWindow *dialog, gpointer data)
{
  PlWindow *self = data;
  DialogSpec *spec = g_object_get_data (G_OBJECT (dialog), "spec");
  if (spec == NULL || self->dialog != dialog)
    return FALSE;
  const char *response = spec->buttons[0];
  for (guint i = 0; spec->buttons[i] != NULL; i += 3)
    if (g_strcmp0 (spec->buttons[i], "cancel") == 0)
      response = "cancel";
  dialog_respond (self, response);
  return TRUE;
}

static void
present_dialog (PlWindow *self, DialogSpec *spec)
{
  GtkWindow *dialog = GTK_WINDOW (gtk_window_new ());
  gtk_window_set_transient_for (dialog, GTK_WINDOW (self));
  gtk_window_set_modal (dialog, TRUE);
  gtk_window_set_destroy_with_parent (dialog, TRUE);
  gtk_window_set_resizable (dialog, FALSE);
  gtk_window_set_title (dialog, spec->heading);
  gtk_widget_add_css_class (GTK_WIDGET (dialog), "message");
  g_object_set_data (G_OBJECT (dialog), "spec", spec);

  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 12);
  gtk_widget_set_margin_top (box, 24);
  gtk_widget_set_margin_bottom (box, 18);
  gtk_widget_set_margin_start (box, 24);
  gtk_widget_set_margin_end (box, 24);
  GtkWidget *heading = gtk_label_new (spec->heading);
  gtk_widget_add_css_class (heading, "title-2");
  gtk_label_set_wrap (GTK_LABEL (heading), TRUE);
  gtk_label_set_max_width_chars (GTK_LABEL (heading), 50);
  gtk_box_append (GTK_BOX (box), heading);
  GtkWidget *body = gtk_label_new (spec->body);
  gtk_label_set_wrap (GTK_LABEL (body), TRUE);
  gtk_label_set_wrap_mode (GTK_LABEL (body), PANGO_WRAP_WORD_CHAR);
  gtk_label_set_max_width_chars (GTK_LABEL (body), 60);
  gtk_label_set_selectable (GTK_LABEL (body), TRUE);
  gtk_label_set_xalign (GTK_LABEL (body), 0);
  gtk_box_append (GTK_BOX (box), body);

  GtkWidget *buttons = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_widget_set_halign (buttons, GTK_ALIGN_END);
  gtk_widget_set_margin_top (buttons, 12);
  GtkWidget *last = NULL;
  for (guint i = 0; spec->buttons[i] != NULL && spec->buttons[i + 1] != NULL; i += 3)
    {
      GtkWidget *b = gtk_button_new_with_mnemonic (spec->buttons[i + 1]);
      g_object_set_data_full (G_OBJECT (b), "response", g_strdup (spec->buttons[i]), g_free);
      if (spec->buttons[i + 2] != NULL && spec->buttons[i + 2][0] != '\0')
        gtk_widget_add_css_class (b, spec->buttons[i + 2]);
      g_signal_connect (b, "clicked", G_CALLBACK (on_dialog_button), self);
      gtk_box_append (GTK_BOX (buttons), b);
      last = b;
      if (spec->buttons[i + 2] == NULL)
        break;
    }
  gtk_box_append (GTK_BOX (box), buttons);
  gtk_window_set_child (dialog, box);

  GtkEventController *shortcuts = gtk_shortcut_controller_new ();
  gtk_shortcut_controller_add_shortcut (GTK_SHORTCUT_CONTROLLER (shortcuts),
                                        gtk_shortcut_new (gtk_keyval_trigger_new (GDK_KEY_Escape, 0),
                                                          gtk_named_action_new ("window.close")));
  gtk_widget_add_controller (GTK_WIDGET (dialog), shortcuts);
  g_signal_connect (dialog, "close-request", G_CALLBACK (on_dialog_close_request), self);

  self->dialog = dialog;
  if (last != NULL)
    {
      /* The default answer has the focus, not the (selectable) text. */
      gtk_window_set_default_widget (dialog, last);
      gtk_window_set_focus (dialog, last);
    }
  gtk_window_present (dialog);
}

static void
present_next_dialog (PlWindow *self)
{
  GQueue *queue = g_object_get_qdata (G_OBJECT (self), dialog_queue_quark ());
  if (self->dialog != NULL || queue == NULL || g_queue_is_empty (queue))
    return;
  present_dialog (self, g_queue_pop_head (queue));
}

void
_pl_window_ask (PlWindow *self, const char *heading, const char *body, const char *const *buttons,
     PlDialogResponse callback, gpointer data, GDestroyNotify destroy)
{
  DialogSpec *spec = g_new0 (DialogSpec, 1);
  spec->heading = g_strdup (heading);
  spec->body = g_strdup (body);
  spec->buttons = g_strdupv ((char **) buttons);
  spec->callback = callback;
  spec->data = data;
  spec->destroy = destroy;
  GQueue *queue = g_object_get_qdata (G_OBJECT (self), dialog_queue_quark ());
  if (queue == NULL)
    {
      queue = g_queue_new ();
      g_object_set_qdata (G_OBJECT (self), dialog_queue_quark (), queue);
    }
  g_queue_push_tail (queue, spec);
  present_next_dialog (self);
}

void
_pl_window_show_error (PlWindow *self, const char *heading, const char *text)
{
  const char *buttons[] = { "close", _("_Close"), "suggested-action", NULL };
  g_free (self->last_error);
  self->last_error = g_strdup (text);
  _pl_window_ask (self, heading, text, buttons, NULL, NULL, NULL);
}

GtkWindow *
pl_window_get_dialog (PlWindow *self)
{
  return self->dialog;
}

void
pl_window_respond (PlWindow *self, const char *response)
{
  dialog_respond (self, response);
}

void
_pl_window_dispose_dialogs (PlWindow *self)
{
  if (self->dialog)
    {
      DialogSpec *spec = g_object_steal_data (G_OBJECT (self->dialog), "spec");
      gtk_window_destroy (self->dialog);
      self->dialog = NULL;
      if (spec)
        dialog_spec_free (spec);
    }
  GQueue *queue = g_object_steal_qdata (G_OBJECT (self), dialog_queue_quark ());
  if (queue)
    g_queue_free_full (queue, (GDestroyNotify) dialog_spec_free);
}

/* ---- recovery ---- */

typedef struct {
  char  *data;
  gsize  len;
  GFile *original;
} Recovery;

static void
recovery_free (gpointer p)
{
  Recovery *r = p;
  g_free (r->data);
  g_clear_object (&r->original);
  g_free (r);
}

static void
on_recovery_response (PlWindow *self, const char *response, gpointer data)
{
  Recovery *r = data;
  if (g_strcmp0 (response, "recover") == 0)
    {
      g_autoptr (GError) error = NULL;
      if (!pl_document_load_data (self->doc, r->data, r->len, _("recovered scene"), r->original, TRUE, &error))
        _pl_window_show_error (self, _("Could Not Recover the Scene"), error->message);
      else
        _pl_window_show_message (self, _("Recovered the unsaved changes. Save them to keep them."));
    }
  else
    pl_document_discard_recovery ();
}

void
pl_window_offer_recovery (PlWindow *self)
{
  Recovery *r = g_new0 (Recovery, 1);
  gint64 saved_at;
  if (!pl_document_find_recovery (&r->data, &r->len, &r->original, &saved_at))
    {
      recovery_free (r);
      return;
    }
  g_autoptr (GDateTime) when = g_date_time_new_from_unix_local (saved_at);
  g_autofree char *time = when ? g_date_time_format (when, "%c") : g_strdup ("");
  g_autofree char *name = r->original ? g_file_get_basename (r->original) : g_strdup (_("Untitled"));
  g_autofree char *body = g_strdup_printf (_("Portolan did not close properly last time. The unsaved changes "
                                             "to “%s” autosaved at %s can be recovered."), name, time);
  const char *buttons[] = {
    "discard", _("_Discard"), "destructive-action",
    "recover", _("_Recover"), "suggested-action",
    NULL
  };
  _pl_window_ask (self, _("Recover Unsaved Changes?"), body, buttons, on_recovery_response, r, recovery_free);
}
