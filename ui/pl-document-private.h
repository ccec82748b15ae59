/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-document-private.h: the document's struct and the functions shared by
 * pl-document.c (scene, model, files, editing), pl-document-pvs.c (the PVS
 * worker) and pl-document-recovery.c (autosave and recovery). */
#pragma once

#include "pl-document.h"
#include "pl-catalog.h"

G_BEGIN_DECLS

struct _PlDocument {
  GObject      parent_instance;

  PlCatalog   *catalog;
  PlScene     *scene;
  PlModel     *model;
  PlCuller    *culler;
  PlPath      *tour;          /* from a path file beside the scene; NULL when the scene has its own */
  PlUndoStack *stack;
  PlChanges    changes;
  GFile       *file;
  char        *title;
  gboolean     base_dirty;    /* recovered: unsaved whatever the undo stack says */
  gboolean     dirty;
  guint        generation;
  gint         selected;

  PlPvs       *pvs;
  guint64      edit_serial;   /* edits so far (undo and redo count) */
  guint64      pvs_serial;    /* edit_serial the PVS was computed at */
  guint        pvs_job;       /* id of the running job, 0 when none */
  guint        pvs_jobs;      /* ids handed out */
  GCancellable *pvs_cancel;
  double       pvs_progress;

  guint        autosave_interval;
  guint        autosave_source;
};

/* Emits "changed"; `changes` may be NULL. */
void _pl_document_emit_changed      (PlDocument *doc, PlDocumentChange flags, const PlChanges *changes);
/* Hands the PVS to the culler when its bitsets still match the scene. */
void _pl_document_sync_culler_pvs   (PlDocument *doc);
/* Starts the autosave timer unless it runs or autosave is off. */
void _pl_document_schedule_autosave (PlDocument *doc);

G_END_DECLS
