/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-teaching-panel-private.h: teaching mode's struct, shared by
 * pl-teaching-panel.c (state, actions, widgets) and pl-teaching-steps.c
 * (the recursion tree and the words for each step). */
#pragma once

#include "pl-teaching-panel.h"

G_BEGIN_DECLS

/* A row of the recursion tree: one trace step. */
#define PL_TYPE_TRACE_ROW (pl_trace_row_get_type ())
G_DECLARE_FINAL_TYPE (PlTraceRow, pl_trace_row, PL, TRACE_ROW, GObject)
guint _pl_trace_row_get_step (gpointer row);

struct _PlTeachingPanel {
  GtkWidget     parent_instance;

  PlDocument   *doc;
  PlGlView     *gl_view;
  PlPlanView   *plan;
  GtkWindow    *window;         /* weak: its actions */
  PlCullMethod  method;

  gboolean      captured;
  PlView        view;
  PlVisibleSet  set;
  PlDvTrace    *trace;
  gint          step;
  guint        *child_start;    /* children of each step (CSR, steps in order) */
  guint        *children;
  guint        *roots;
  guint         n_roots;
  char         *description;

  GtkWidget    *position_label;
  GtkWidget    *description_label;
  GtkWidget    *list;
  GtkTreeListModel *tree;
  GtkSingleSelection *selection;
  gboolean      selecting;
};

/* Rebuilds the tree from the recorded trace (empty when nothing is). */
void  _pl_teaching_rebuild_tree     (PlTeachingPanel *self);
/* The position of `step` in the flattened tree, expanding collapsed
 * ancestors; GTK_INVALID_LIST_POSITION when it is not there. */
guint _pl_teaching_row_position     (PlTeachingPanel *self, guint step);
/* The sentence explaining step i (newly allocated). */
char *_pl_teaching_step_description (PlTeachingPanel *self, guint i);
/* The list's factory callbacks; `data` is the panel. */
void  _pl_teaching_setup_row        (GtkSignalListItemFactory *factory, GtkListItem *item, gpointer data);
void  _pl_teaching_bind_row         (GtkSignalListItemFactory *factory, GtkListItem *item, gpointer data);

G_END_DECLS
