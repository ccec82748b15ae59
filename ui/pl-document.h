/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-document.h: the open scene and everything that depends on it.
 *
 * A PlDocument owns the scene, the model built from it, the culler over both,
 * the undo stack, the file it came from, its dirty state, the PVS (computed
 * on demand on a worker thread) and the autosave to a recovery file. Every
 * edit goes through pl_document_execute() (or undo/redo): the command
 * mutates the scene, the model is patched (moved objects, swung doors) or
 * rebuilt (objects added or removed, openings cut), and "changed" tells the
 * views, so dynamic visibility shows the edit on the very next frame.
 *
 * Views keep no pointer into the document across a "changed" signal whose
 * flags include PL_DOCUMENT_MODEL or PL_DOCUMENT_SCENE: those replace the
 * model (and the scene) the old pointers pointed to. */
#pragma once

#include <gio/gio.h>

#include "pl-scene.h"
#include "pl-model.h"
#include "pl-cull.h"
#include "pl-pvs.h"
#include "pl-command.h"

G_BEGIN_DECLS

#define PL_TYPE_DOCUMENT (pl_document_get_type ())
G_DECLARE_FINAL_TYPE (PlDocument, pl_document, PL, DOCUMENT, GObject)

typedef enum {
  PL_DOCUMENT_SCENE   = 1 << 0,  /* a new scene was opened: reset the view */
  PL_DOCUMENT_MODEL   = 1 << 1,  /* the model and the culler were replaced */
  PL_DOCUMENT_OBJECTS = 1 << 2,  /* objects moved: their model blocks were rewritten */
  PL_DOCUMENT_DOORS   = 1 << 3,  /* doors swung: their leaves were rewritten */
  PL_DOCUMENT_PVS     = 1 << 4,  /* the PVS, its progress or its staleness changed */
} PlDocumentChange;

PlDocument   *pl_document_new                (void);

/* Opens a scene file. All or nothing: on failure the error carries the
 * loader's message (file:line:column: JSON path: problem) and the document is
 * untouched. Clears the undo stack; the document is clean afterwards. */
gboolean      pl_document_load               (PlDocument *doc, GFile *file, GError **error);
/* Like pl_document_load() from bytes already read (a recovery file): `file`
 * (may be NULL) becomes the document's file, and the document is dirty when
 * `dirty` is TRUE. `display_name` names the source in messages. */
gboolean      pl_document_load_data          (PlDocument *doc, const char *data, gsize len,
                                              const char *display_name, GFile *file,
                                              gboolean dirty, GError **error);
/* Saves atomically to `file` (NULL: the current file, which must exist) and
 * makes it the document's file; the document becomes clean. */
gboolean      pl_document_save               (PlDocument *doc, GFile *file, GError **error);

/* NULL until a scene is loaded. Borrowed; see the file comment. */
PlScene      *pl_document_get_scene          (PlDocument *doc);
PlModel      *pl_document_get_model          (PlDocument *doc);
PlCuller     *pl_document_get_culler         (PlDocument *doc);
/* The walkthrough tour: the scene's first path, or the "NAME-tour.json" path
 * file found beside the scene file (or in ../paths/); NULL when none. */
const PlPath *pl_document_get_tour           (PlDocument *doc);
/* Bumped whenever the model is replaced, so views can tell stale state. */
guint         pl_document_get_generation     (PlDocument *doc);

GFile        *pl_document_get_file           (PlDocument *doc);
/* The file's display name, or the scene's name, or "Untitled". */
const char   *pl_document_get_title          (PlDocument *doc);
gboolean      pl_document_get_dirty          (PlDocument *doc);

/* Runs `command` (ownership taken) through the undo stack and updates the
 * model; emits "changed". */
void          pl_document_execute            (PlDocument *doc, PlCommand *command);
gboolean      pl_document_undo               (PlDocument *doc);
gboolean      pl_document_redo               (PlDocument *doc);
gboolean      pl_document_can_undo           (PlDocument *doc);
gboolean      pl_document_can_redo           (PlDocument *doc);
const PlCommand *pl_document_peek_undo       (PlDocument *doc);
const PlCommand *pl_document_peek_redo       (PlDocument *doc);

/* The selected object (for turning and deleting), or -1. */
gint          pl_document_get_selected       (PlDocument *doc);
void          pl_document_set_selected       (PlDocument *doc, gint object);

/* The PVS: NULL until computed. Stale once the scene has been edited since;
 * pl_document_get_edits_since_pvs() counts those edits (undo and redo count). */
const PlPvs  *pl_document_get_pvs            (PlDocument *doc);
gboolean      pl_document_pvs_is_stale       (PlDocument *doc);
guint         pl_document_get_edits_since_pvs (PlDocument *doc);
/* Starts computing the PVS of the current scene on a worker thread (no-op
 * while one is running); progress and the result arrive as "changed" with
 * PL_DOCUMENT_PVS. */
void          pl_document_compute_pvs        (PlDocument *doc);
void          pl_document_cancel_pvs         (PlDocument *doc);
gboolean      pl_document_is_computing_pvs   (PlDocument *doc);
/* In [0, 1] while computing. */
double        pl_document_get_pvs_progress   (PlDocument *doc);

/* Autosave: `seconds` after the first unsaved edit the scene is written to
 * the recovery file (0 turns autosave off). The recovery file is removed
 * once the document is saved, reopened or closed cleanly. */
void          pl_document_set_autosave_interval (PlDocument *doc, guint seconds);
gboolean      pl_document_autosave_now       (PlDocument *doc, GError **error);
/* Removes the recovery file (the user discarded the changes, or quits after saving). */
void          pl_document_discard_recovery   (void);
/* The recovery file left by a session that did not end cleanly: TRUE with
 * its scene bytes, the file it was editing (may be NULL) and when it was
 * written (seconds since the epoch). */
gboolean      pl_document_find_recovery      (char **data, gsize *len, GFile **original,
                                              gint64 *saved_at);
/* Where the recovery file lives ($XDG_STATE_HOME/portolan/recovery.json). */
char         *pl_document_recovery_path      (void);

G_END_DECLS
