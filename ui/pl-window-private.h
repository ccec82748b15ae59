/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-window-private.h: the window's struct and the functions shared by
 * pl-window.c (construction, properties, keeping the widgets current),
 * pl-window-files.c (open, save, dialogs, recovery, drops, recent files) and
 * pl-window-edit.c (the editing actions). */
#pragma once

#include "pl-window.h"
#include "pl-catalog-panel.h"

G_BEGIN_DECLS

struct _PlWindow {
  GtkApplicationWindow parent_instance;

  /* Template children */
  GtkLabel       *title_label;
  GtkLabel       *subtitle_label;
  GtkDropDown    *method_dropdown;
  GtkWidget      *play_button;
  GtkWidget      *undo_button;
  GtkWidget      *redo_button;
  GtkPaned       *side_paned;
  GtkPaned       *main_paned;
  guint           plan_restore;    /* idle giving the plan its stored width back (pl-window.c) */
  GtkBox         *plan_view_slot;
  GtkBox         *stats_slot;
  GtkBox         *teaching_slot;
  GtkWidget      *side_panel;
  PlGlView       *gl_view;
  GtkWidget      *empty_label;
  GtkRevealer    *message_revealer;
  GtkLabel       *message_label;
  GtkStack       *side_stack;
  PlCatalogPanel *catalog_panel;
  GMenu          *recent_menu;

  PlDocument     *doc;
  GSettings      *settings;
  char           *method;
  char           *tool;
  gboolean        side_panel_visible;
  gboolean        benchmark;        /* measuring (pl-benchmark.h): the user's state is left alone */
  char           *last_error;
  guint           message_timeout;

  /* Files */
  GtkWindow      *dialog;           /* the modal question or error being shown */
  GtkFileChooserNative *chooser;
  gboolean        close_confirmed;
  gulong          recent_changed_id;
};

/* A short message over the 3D view that goes away by itself. */
void  _pl_window_show_message   (PlWindow *self, const char *text);
typedef void (*PlDialogResponse) (PlWindow *self, const char *response, gpointer data);

/* Asks a modal question (one after the other when several are asked at
 * once). `buttons` are triples: response, mnemonic label, style class or ""
 * (NULL-terminated); the last button is the default. `callback` (may be
 * NULL) gets the response; `destroy` frees `data` afterwards. */
void  _pl_window_ask            (PlWindow *self, const char *heading, const char *body,
                                 const char *const *buttons, PlDialogResponse callback, gpointer data,
                                 GDestroyNotify destroy);
void  _pl_window_dispose_dialogs (PlWindow *self);
/* A modal error dialog; its text is kept as the last error. */
void  _pl_window_show_error     (PlWindow *self, const char *heading, const char *text);
/* The translated label of a furniture type ("Desk"). */
const char *_pl_window_type_label (PlWindow *self, gint type);

void  _pl_window_class_init_files (GtkWidgetClass *widget_class);
void  _pl_window_init_files       (PlWindow *self);
void  _pl_window_dispose_files    (PlWindow *self);
gboolean _pl_window_close_request (GtkWindow *window);
void  _pl_window_class_init_edit  (GtkWidgetClass *widget_class);

/* pl-window-plan-width.c: shows the stored plan width and keeps the setting
 * as the user sets it (not as a narrow window clamps it). Call once the
 * window's settings exist. */
void _pl_window_init_plan_width (PlWindow *self);

G_END_DECLS
