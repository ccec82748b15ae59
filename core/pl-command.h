/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-command.h: undoable edits of a scene and the undo stack.
 *
 * Every edit the application makes goes through a PlCommand: setting the
 * poses of objects (a move or a turn, with whatever rests on the piece),
 * adding and deleting objects, opening and closing doors, cutting a new
 * opening. A command is built against the scene it will change and captures
 * what it needs to undo exactly: running it and undoing it leaves the scene
 * with the same primary fields and the same derived fields (so the saved
 * bytes are identical); only scene->revision moves on. Commands never fail
 * once built: everything that can go wrong is checked by the constructor.
 *
 * After each do or undo the caller learns what changed through PlChanges, so
 * it can update the model (pl_model_update_object/door) or rebuild it. */
#pragma once

#include "pl-types.h"
#include "pl-array.h"
#include "pl-scene.h"

G_BEGIN_DECLS

#define PL_COMMAND_ERROR (pl_command_error_quark ())
GQuark pl_command_error_quark (void);

typedef enum {
  PL_COMMAND_ERROR_INDEX,    /* an object, opening or type that does not exist */
  PL_COMMAND_ERROR_KIND,     /* a door command on a window, ... */
  PL_COMMAND_ERROR_NO_CHANGE,/* the command would change nothing */
} PlCommandError;

typedef enum {
  PL_COMMAND_MOVE,
  PL_COMMAND_ROTATE,
  PL_COMMAND_ADD,
  PL_COMMAND_DELETE,
  PL_COMMAND_DOOR,
  PL_COMMAND_CUT_OPENING,
} PlCommandKind;

typedef enum {
  PL_CHANGE_OBJECTS   = 1 << 0,  /* transforms of the objects listed in `objects` changed */
  PL_CHANGE_DOORS     = 1 << 1,  /* open states of the openings listed in `openings` changed */
  PL_CHANGE_STRUCTURE = 1 << 2,  /* objects were added or removed: object indices shifted */
  PL_CHANGE_TOPOLOGY  = 1 << 3,  /* walls, openings or portals changed: triangle ids are void */
} PlChangeFlags;

/* What a do or undo changed. With STRUCTURE or TOPOLOGY the lists are not
 * meaningful and the model must be rebuilt. Lists are sorted, no duplicates. */
typedef struct {
  PlChangeFlags flags;
  PL_ARRAY (guint) objects;
  PL_ARRAY (guint) openings;
} PlChanges;

void pl_changes_clear (PlChanges *changes);   /* frees the lists and resets */
void pl_changes_reset (PlChanges *changes);   /* empties, keeps the memory */
/* TRUE when the model cannot be patched in place and must be rebuilt. */
static inline gboolean pl_changes_need_rebuild (const PlChanges *c)
{
  return (c->flags & (PL_CHANGE_STRUCTURE | PL_CHANGE_TOPOLOGY)) != 0;
}

/* Where an object stands: the primary fields a move or a turn changes. */
typedef struct {
  guint  object;
  PlVec3 position;    /* z is the absolute height of the base */
  double yaw;
} PlObjectPose;

typedef PL_ARRAY (PlObjectPose) PlPoseArray;

typedef struct _PlCommand PlCommand;

/* Sets the poses of n objects in one step (kind MOVE or ROTATE, for the
 * label). Each object may appear once. The current poses are captured for
 * undo. NULL with PL_COMMAND_ERROR_INDEX on a bad index, NO_CHANGE when
 * every pose equals the current one. */
PlCommand    *pl_command_new_set_poses    (const PlScene *scene, PlCommandKind kind,
                                           const PlObjectPose *poses, guint n, GError **error);
/* Adds an object of catalog `type` at the end of the object list. */
PlCommand    *pl_command_new_add_object   (const PlScene *scene, guint type, guint storey,
                                           PlVec3 position, double yaw, PlVec3 scale, GError **error);
/* Deletes object `object`; undo puts it back at the same index. */
PlCommand    *pl_command_new_delete_object (const PlScene *scene, guint object, GError **error);
/* Opens or closes a door. KIND error on a window, NO_CHANGE when already so. */
PlCommand    *pl_command_new_set_door     (const PlScene *scene, guint opening, gboolean open,
                                           GError **error);
/* Replaces the scene's walls, openings and portals by the given arrays (the
 * state after a topology edit such as cutting an opening; see
 * pl-edit-opening.h) and calls pl_scene_finish(). The current arrays are
 * captured for undo. The arrays are copied. */
PlCommand    *pl_command_new_topology     (const PlScene *scene, PlCommandKind kind,
                                           const PlWall *walls, guint n_walls,
                                           const PlOpening *openings, guint n_openings,
                                           const PlPortal *portals, guint n_portals);
/* A sequence run as one step: done in order, undone in reverse. Takes
 * ownership of the n children (the array itself is copied). */
PlCommand    *pl_command_new_group        (PlCommandKind kind, PlCommand **children, guint n);

void          pl_command_free             (PlCommand *command);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlCommand, pl_command_free)

PlCommandKind pl_command_get_kind         (const PlCommand *command);
/* The object (MOVE, ROTATE, DELETE: the first one; ADD: the new one's index
 * once done) or opening (DOOR, CUT_OPENING: the new one) the command is
 * about, for labels and selection; -1 when none. */
gint          pl_command_get_subject      (const PlCommand *command);
/* The catalog type of the subject object, or -1 (for labels such as "Move Desk"). */
gint          pl_command_get_subject_type (const PlCommand *command);

/* Consecutive commands with the same non-zero merge key, the same kind and
 * the same objects are merged on the undo stack into one step (a drag in the
 * plan view is many small moves but one undo). Only pose commands merge. */
void          pl_command_set_merge_key    (PlCommand *command, guint key);

/* Runs or reverts a command directly (the undo stack calls these). `changes`
 * (may be NULL) is reset and filled. Undo must follow do on the same scene. */
void          pl_command_do               (PlCommand *command, PlScene *scene, PlChanges *changes);
void          pl_command_undo             (PlCommand *command, PlScene *scene, PlChanges *changes);

typedef struct _PlUndoStack PlUndoStack;

/* An empty stack keeping at most `limit` steps (0: unlimited); the oldest
 * steps are dropped beyond it. A new stack is clean. */
PlUndoStack     *pl_undo_stack_new        (guint limit);
void             pl_undo_stack_free       (PlUndoStack *stack);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlUndoStack, pl_undo_stack_free)

/* Does `command` on `scene` and records it (ownership taken), dropping every
 * step that could be redone. Merges into the top step when allowed (see
 * pl_command_set_merge_key). `changes` may be NULL. */
void             pl_undo_stack_push       (PlUndoStack *stack, PlScene *scene, PlCommand *command,
                                           PlChanges *changes);
/* Undoes (redoes) one step; FALSE when there is none. */
gboolean         pl_undo_stack_undo       (PlUndoStack *stack, PlScene *scene, PlChanges *changes);
gboolean         pl_undo_stack_redo       (PlUndoStack *stack, PlScene *scene, PlChanges *changes);
gboolean         pl_undo_stack_can_undo   (const PlUndoStack *stack);
gboolean         pl_undo_stack_can_redo   (const PlUndoStack *stack);
/* The step Undo (Redo) would revert (redo), or NULL; owned by the stack. */
const PlCommand *pl_undo_stack_peek_undo  (const PlUndoStack *stack);
const PlCommand *pl_undo_stack_peek_redo  (const PlUndoStack *stack);
/* Steps that can be undone. */
guint            pl_undo_stack_depth      (const PlUndoStack *stack);
/* Drops every step; the stack becomes clean. */
void             pl_undo_stack_clear      (PlUndoStack *stack);
/* The current state is the saved one (after a save). */
void             pl_undo_stack_mark_clean (PlUndoStack *stack);
/* TRUE when undo and redo have returned to the state last marked clean. A
 * clean state dropped from the stack or branched away from never returns. */
gboolean         pl_undo_stack_is_clean   (const PlUndoStack *stack);

G_END_DECLS
