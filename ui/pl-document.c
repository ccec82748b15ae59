/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-document"
#include "config.h"

#include <errno.h>
#include <string.h>

#include <glib/gi18n.h>
#include <glib/gstdio.h>

#include "pl-document.h"
#include "pl-catalog.h"
#include "pl-scene-io.h"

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

G_DEFINE_FINAL_TYPE (PlDocument, pl_document, G_TYPE_OBJECT)

enum {
  PROP_0,
  PROP_TITLE,
  PROP_DIRTY,
  PROP_CAN_UNDO,
  PROP_CAN_REDO,
  PROP_SELECTED,
  N_PROPS
};
static GParamSpec *props[N_PROPS];

enum { SIGNAL_CHANGED, N_SIGNALS };
static guint signals[N_SIGNALS];

static void
pl_document_dispose (GObject *object)
{
  PlDocument *doc = PL_DOCUMENT (object);
  g_clear_handle_id (&doc->autosave_source, g_source_remove);
  if (doc->pvs_cancel)
    g_cancellable_cancel (doc->pvs_cancel);
  g_clear_object (&doc->pvs_cancel);
  g_clear_object (&doc->file);
  G_OBJECT_CLASS (pl_document_parent_class)->dispose (object);
}

static void
pl_document_finalize (GObject *object)
{
  PlDocument *doc = PL_DOCUMENT (object);
  g_clear_pointer (&doc->culler, pl_culler_free);
  g_clear_pointer (&doc->pvs, pl_pvs_free);
  g_clear_pointer (&doc->model, pl_model_free);
  g_clear_pointer (&doc->scene, pl_scene_free);
  g_clear_pointer (&doc->tour, pl_path_free);
  g_clear_pointer (&doc->stack, pl_undo_stack_free);
  g_clear_pointer (&doc->catalog, pl_catalog_unref);
  pl_changes_clear (&doc->changes);
  g_free (doc->title);
  G_OBJECT_CLASS (pl_document_parent_class)->finalize (object);
}

static void
pl_document_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  PlDocument *doc = PL_DOCUMENT (object);
  switch (prop_id)
    {
    case PROP_TITLE: g_value_set_string (value, pl_document_get_title (doc)); break;
    case PROP_DIRTY: g_value_set_boolean (value, doc->dirty); break;
    case PROP_CAN_UNDO: g_value_set_boolean (value, pl_document_can_undo (doc)); break;
    case PROP_CAN_REDO: g_value_set_boolean (value, pl_document_can_redo (doc)); break;
    case PROP_SELECTED: g_value_set_int (value, doc->selected); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
pl_document_set_property (GObject *object, guint prop_id, const GValue *value, GParamSpec *pspec)
{
  PlDocument *doc = PL_DOCUMENT (object);
  switch (prop_id)
    {
    case PROP_SELECTED: pl_document_set_selected (doc, g_value_get_int (value)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
pl_document_class_init (PlDocumentClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  object_class->dispose = pl_document_dispose;
  object_class->finalize = pl_document_finalize;
  object_class->get_property = pl_document_get_property;
  object_class->set_property = pl_document_set_property;

  props[PROP_TITLE] = g_param_spec_string ("title", NULL, NULL, NULL,
                                           G_PARAM_READABLE | G_PARAM_STATIC_STRINGS);
  props[PROP_DIRTY] = g_param_spec_boolean ("dirty", NULL, NULL, FALSE,
                                            G_PARAM_READABLE | G_PARAM_STATIC_STRINGS);
  props[PROP_CAN_UNDO] = g_param_spec_boolean ("can-undo", NULL, NULL, FALSE,
                                               G_PARAM_READABLE | G_PARAM_STATIC_STRINGS);
  props[PROP_CAN_REDO] = g_param_spec_boolean ("can-redo", NULL, NULL, FALSE,
                                               G_PARAM_READABLE | G_PARAM_STATIC_STRINGS);
  props[PROP_SELECTED] = g_param_spec_int ("selected", NULL, NULL, -1, G_MAXINT, -1,
                                           G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, props);

  /**
   * PlDocument::changed:
   * @flags: PlDocumentChange
   * @changes: (nullable): the PlChanges of the edit (object and opening
   *   lists), valid during the emission only
   */
  signals[SIGNAL_CHANGED] = g_signal_new ("changed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST,
                                          0, NULL, NULL, NULL, G_TYPE_NONE, 2, G_TYPE_UINT, G_TYPE_POINTER);
}

static void
pl_document_init (PlDocument *doc)
{
  doc->catalog = pl_catalog_new ();
  doc->stack = pl_undo_stack_new (1000);
  doc->selected = -1;
  doc->autosave_interval = 30;
}

PlDocument *
pl_document_new (void)
{
  return g_object_new (PL_TYPE_DOCUMENT, NULL);
}

static void
emit_changed (PlDocument *doc, PlDocumentChange flags, const PlChanges *changes)
{
  g_signal_emit (doc, signals[SIGNAL_CHANGED], 0, (guint) flags, (gpointer) changes);
}

/* ---- state ---- */

static void
update_dirty (PlDocument *doc)
{
  gboolean dirty = doc->base_dirty || !pl_undo_stack_is_clean (doc->stack);
  if (dirty != doc->dirty)
    {
      doc->dirty = dirty;
      g_object_notify_by_pspec (G_OBJECT (doc), props[PROP_DIRTY]);
    }
  g_object_notify_by_pspec (G_OBJECT (doc), props[PROP_CAN_UNDO]);
  g_object_notify_by_pspec (G_OBJECT (doc), props[PROP_CAN_REDO]);
}

static void
set_title (PlDocument *doc)
{
  g_free (doc->title);
  if (doc->file != NULL)
    {
      g_autofree char *base = g_file_get_basename (doc->file);
      doc->title = g_filename_display_name (base);
    }
  else if (doc->scene != NULL && doc->scene->name[0] != '\0')
    doc->title = g_strdup (doc->scene->name);
  else
    doc->title = g_strdup (_("Untitled"));
  g_object_notify_by_pspec (G_OBJECT (doc), props[PROP_TITLE]);
}

/* The PVS is handed to the culler only while its bitsets match the scene:
 * once objects are added or removed it no longer describes them. */
static void
sync_culler_pvs (PlDocument *doc)
{
  gboolean fits = doc->pvs != NULL && doc->scene != NULL && doc->scene->cells.n > 0 &&
                  pl_pvs_cells (doc->pvs, 0)->n_bits == doc->scene->cells.n &&
                  pl_pvs_objects (doc->pvs, 0)->n_bits == doc->scene->objects.n;
  if (doc->culler)
    pl_culler_set_pvs (doc->culler, fits ? doc->pvs : NULL);
}

/* Rebuilds the model and the culler from the scene. */
static void
rebuild_model (PlDocument *doc)
{
  PlModel *model = pl_model_build (doc->scene);
  PlCuller *culler = pl_culler_new (doc->scene, model);
  g_clear_pointer (&doc->culler, pl_culler_free);
  g_clear_pointer (&doc->model, pl_model_free);
  doc->model = model;
  doc->culler = culler;
  doc->generation++;
  sync_culler_pvs (doc);
}

static char *
recovery_dir (void)
{
  return g_build_filename (g_get_user_state_dir (), "portolan", NULL);
}

char *
pl_document_recovery_path (void)
{
  g_autofree char *dir = recovery_dir ();
  return g_build_filename (dir, "recovery.json", NULL);
}

static char *
recovery_info_path (void)
{
  g_autofree char *dir = recovery_dir ();
  return g_build_filename (dir, "recovery.ini", NULL);
}

void
pl_document_discard_recovery (void)
{
  g_autofree char *path = pl_document_recovery_path ();
  g_autofree char *info = recovery_info_path ();
  g_unlink (path);
  g_unlink (info);
}

static gboolean
autosave_cb (gpointer data)
{
  PlDocument *doc = data;
  g_autoptr (GError) error = NULL;
  doc->autosave_source = 0;
  if (!doc->dirty)
    pl_document_discard_recovery ();
  else if (!pl_document_autosave_now (doc, &error))
    g_warning ("Could not write the recovery file: %s", error->message);
  return G_SOURCE_REMOVE;
}

static void
schedule_autosave (PlDocument *doc)
{
  if (doc->autosave_interval == 0 || doc->autosave_source != 0)
    return;
  doc->autosave_source = g_timeout_add_seconds (doc->autosave_interval, autosave_cb, doc);
  g_source_set_name_by_id (doc->autosave_source, "[portolan] autosave");
}

void
pl_document_set_autosave_interval (PlDocument *doc, guint seconds)
{
  doc->autosave_interval = seconds;
  g_clear_handle_id (&doc->autosave_source, g_source_remove);
  if (doc->dirty)
    schedule_autosave (doc);
}

gboolean
pl_document_autosave_now (PlDocument *doc, GError **error)
{
  g_return_val_if_fail (doc->scene != NULL, FALSE);
  g_autofree char *dir = recovery_dir ();
  if (g_mkdir_with_parents (dir, 0700) != 0)
    {
      int errsv = errno;
      g_set_error (error, G_IO_ERROR, g_io_error_from_errno (errsv), "%s: %s", dir, g_strerror (errsv));
      return FALSE;
    }
  gsize len;
  g_autofree char *data = pl_scene_to_data (doc->scene, &len);
  g_autofree char *path = pl_document_recovery_path ();
  if (!pl_file_write_atomic (path, data, len, error))
    return FALSE;

  g_autoptr (GKeyFile) kf = g_key_file_new ();
  g_autofree char *uri = doc->file ? g_file_get_uri (doc->file) : g_strdup ("");
  g_key_file_set_string (kf, "recovery", "file", uri);
  g_key_file_set_int64 (kf, "recovery", "saved", g_get_real_time () / G_USEC_PER_SEC);
  gsize info_len;
  g_autofree char *info = g_key_file_to_data (kf, &info_len, NULL);
  g_autofree char *info_path = recovery_info_path ();
  return pl_file_write_atomic (info_path, info, info_len, error);
}

gboolean
pl_document_find_recovery (char **data, gsize *len, GFile **original, gint64 *saved_at)
{
  g_autofree char *path = pl_document_recovery_path ();
  g_autofree char *info_path = recovery_info_path ();
  if (!g_file_get_contents (path, data, len, NULL))
    return FALSE;
  *original = NULL;
  *saved_at = 0;
  g_autoptr (GKeyFile) kf = g_key_file_new ();
  if (g_key_file_load_from_file (kf, info_path, G_KEY_FILE_NONE, NULL))
    {
      g_autofree char *uri = g_key_file_get_string (kf, "recovery", "file", NULL);
      if (uri != NULL && uri[0] != '\0')
        *original = g_file_new_for_uri (uri);
      *saved_at = g_key_file_get_int64 (kf, "recovery", "saved", NULL);
    }
  return TRUE;
}

/* ---- loading and saving ---- */

/* The tour of a scene file without paths of its own: NAME-tour.json beside
 * it, or in ../paths/ (the layout of resources/). */
static PlPath *
find_tour (GFile *file)
{
  if (file == NULL)
    return NULL;
  g_autofree char *path = g_file_get_path (file);
  if (path == NULL)
    return NULL;
  g_autofree char *dir = g_path_get_dirname (path);
  g_autofree char *base = g_path_get_basename (path);
  if (g_str_has_suffix (base, ".json"))
    base[strlen (base) - 5] = '\0';
  g_autofree char *name = g_strconcat (base, "-tour.json", NULL);
  g_autofree char *beside = g_build_filename (dir, name, NULL);
  g_autofree char *paths = g_build_filename (dir, "..", "paths", name, NULL);
  const char *candidates[] = { beside, paths };
  for (guint i = 0; i < G_N_ELEMENTS (candidates); i++)
    {
      g_autoptr (GError) error = NULL;
      if (!g_file_test (candidates[i], G_FILE_TEST_IS_REGULAR))
        continue;
      PlPath *tour = pl_path_load (candidates[i], &error);
      if (tour != NULL)
        return tour;
      g_debug ("Ignoring the tour %s: %s", candidates[i], error->message);
    }
  return NULL;
}

/* Makes `scene` (ownership taken) the document's scene. */
static void
replace_scene (PlDocument *doc, PlScene *scene, GFile *file, gboolean dirty)
{
  PlScene *old_scene = doc->scene;
  PlModel *old_model = doc->model;
  PlCuller *old_culler = doc->culler;

  pl_document_cancel_pvs (doc);
  doc->scene = scene;
  doc->model = NULL;
  doc->culler = NULL;
  g_clear_pointer (&doc->pvs, pl_pvs_free);
  g_clear_pointer (&doc->tour, pl_path_free);
  if (scene->paths.n == 0)
    doc->tour = find_tour (file);
  g_set_object (&doc->file, file);
  rebuild_model (doc);
  pl_undo_stack_clear (doc->stack);
  doc->base_dirty = dirty;
  doc->edit_serial = doc->pvs_serial = 0;
  doc->selected = -1;
  set_title (doc);
  update_dirty (doc);
  g_clear_handle_id (&doc->autosave_source, g_source_remove);
  if (dirty)
    schedule_autosave (doc);

  /* Views drop every pointer into the old scene during the emission. */
  emit_changed (doc, PL_DOCUMENT_SCENE | PL_DOCUMENT_MODEL | PL_DOCUMENT_PVS, NULL);
  g_object_notify_by_pspec (G_OBJECT (doc), props[PROP_SELECTED]);
  pl_culler_free (old_culler);
  pl_model_free (old_model);
  pl_scene_free (old_scene);
}

gboolean
pl_document_load (PlDocument *doc, GFile *file, GError **error)
{
  g_autofree char *path = g_file_get_path (file);
  if (path == NULL)
    {
      g_autofree char *uri = g_file_get_uri (file);
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED, _("%s is not a local file"), uri);
      return FALSE;
    }
  PlScene *scene = pl_scene_load (path, doc->catalog, error);
  if (scene == NULL)
    return FALSE;
  replace_scene (doc, scene, file, FALSE);
  return TRUE;
}

gboolean
pl_document_load_data (PlDocument *doc, const char *data, gsize len, const char *display_name,
                       GFile *file, gboolean dirty, GError **error)
{
  PlScene *scene = pl_scene_load_from_data (data, len, display_name, doc->catalog, error);
  if (scene == NULL)
    return FALSE;
  replace_scene (doc, scene, file, dirty);
  return TRUE;
}

gboolean
pl_document_save (PlDocument *doc, GFile *file, GError **error)
{
  g_return_val_if_fail (doc->scene != NULL, FALSE);
  GFile *target = file ? file : doc->file;
  g_return_val_if_fail (target != NULL, FALSE);
  g_autofree char *path = g_file_get_path (target);
  if (path == NULL)
    {
      g_autofree char *uri = g_file_get_uri (target);
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED, _("%s is not a local file"), uri);
      return FALSE;
    }
  if (!pl_scene_save (doc->scene, path, error))
    return FALSE;
  if (target != doc->file)
    {
      g_set_object (&doc->file, target);
      set_title (doc);
    }
  pl_undo_stack_mark_clean (doc->stack);
  doc->base_dirty = FALSE;
  update_dirty (doc);
  g_clear_handle_id (&doc->autosave_source, g_source_remove);
  pl_document_discard_recovery ();
  return TRUE;
}

/* ---- accessors ---- */

PlScene *pl_document_get_scene (PlDocument *doc) { return doc->scene; }
PlModel *pl_document_get_model (PlDocument *doc) { return doc->model; }
PlCuller *pl_document_get_culler (PlDocument *doc) { return doc->culler; }
guint pl_document_get_generation (PlDocument *doc) { return doc->generation; }
GFile *pl_document_get_file (PlDocument *doc) { return doc->file; }
gboolean pl_document_get_dirty (PlDocument *doc) { return doc->dirty; }
gint pl_document_get_selected (PlDocument *doc) { return doc->selected; }
const PlPvs *pl_document_get_pvs (PlDocument *doc) { return doc->pvs; }
gboolean pl_document_is_computing_pvs (PlDocument *doc) { return doc->pvs_job != 0; }
double pl_document_get_pvs_progress (PlDocument *doc) { return doc->pvs_progress; }
gboolean pl_document_can_undo (PlDocument *doc) { return pl_undo_stack_can_undo (doc->stack); }
gboolean pl_document_can_redo (PlDocument *doc) { return pl_undo_stack_can_redo (doc->stack); }
const PlCommand *pl_document_peek_undo (PlDocument *doc) { return pl_undo_stack_peek_undo (doc->stack); }
const PlCommand *pl_document_peek_redo (PlDocument *doc) { return pl_undo_stack_peek_redo (doc->stack); }

const char *
pl_document_get_title (PlDocument *doc)
{
  return doc->title ? doc->title : _("Untitled");
}

const PlPath *
pl_document_get_tour (PlDocument *doc)
{
  if (doc->scene != NULL && doc->scene->paths.n > 0)
    return doc->scene->paths.v[0];
  return doc->tour;
}

void
pl_document_set_selected (PlDocument *doc, gint object)
{
  if (doc->scene == NULL || object < -1 || object >= (gint) doc->scene->objects.n)
    object = -1;
  if (object == doc->selected)
    return;
  doc->selected = object;
  g_object_notify_by_pspec (G_OBJECT (doc), props[PROP_SELECTED]);
}

gboolean
pl_document_pvs_is_stale (PlDocument *doc)
{
  return doc->pvs == NULL || doc->scene == NULL || pl_pvs_is_stale (doc->pvs, doc->scene);
}

guint
pl_document_get_edits_since_pvs (PlDocument *doc)
{
  return (guint) (doc->edit_serial - doc->pvs_serial);
}

/* ---- editing ---- */

/* After a do or undo: patch or rebuild the model, keep the selection
 * meaningful, tell the views. */
static void
after_edit (PlDocument *doc, const PlCommand *command, gboolean undone)
{
  PlChanges *ch = &doc->changes;
  PlDocumentChange flags = PL_DOCUMENT_PVS;
  if (pl_changes_need_rebuild (ch))
    {
      PlModel *old_model = doc->model;
      PlCuller *old_culler = doc->culler;
      doc->model = NULL;
      doc->culler = NULL;
      rebuild_model (doc);
      flags |= PL_DOCUMENT_MODEL;
      /* The old model outlives the emission: views compare generations. */
      emit_changed (doc, flags, ch);
      pl_culler_free (old_culler);
      pl_model_free (old_model);
    }
  else
    {
      for (guint i = 0; i < ch->objects.n; i++)
        pl_model_update_object (doc->model, doc->scene, ch->objects.v[i]);
      for (guint i = 0; i < ch->openings.n; i++)
        pl_model_update_door (doc->model, doc->scene, ch->openings.v[i]);
      if (ch->flags & PL_CHANGE_OBJECTS)
        flags |= PL_DOCUMENT_OBJECTS;
      if (ch->flags & PL_CHANGE_DOORS)
        flags |= PL_DOCUMENT_DOORS;
      emit_changed (doc, flags, ch);
    }

  gint subject = pl_command_get_subject (command);
  switch (pl_command_get_kind (command))
    {
    case PL_COMMAND_ADD:
      pl_document_set_selected (doc, undone ? -1 : subject);
      break;
    case PL_COMMAND_DELETE:
      pl_document_set_selected (doc, undone ? subject : -1);
      break;
    case PL_COMMAND_MOVE:
    case PL_COMMAND_ROTATE:
      pl_document_set_selected (doc, subject);
      break;
    case PL_COMMAND_DOOR:
    case PL_COMMAND_CUT_OPENING:
      break;
    }
  if (doc->selected >= (gint) doc->scene->objects.n)
    pl_document_set_selected (doc, -1);

  doc->edit_serial++;
  update_dirty (doc);
  if (doc->dirty)
    schedule_autosave (doc);
}

void
pl_document_execute (PlDocument *doc, PlCommand *command)
{
  g_return_if_fail (doc->scene != NULL && command != NULL);
  pl_undo_stack_push (doc->stack, doc->scene, command, &doc->changes);
  /* The stack may have merged the command into its top step. */
  after_edit (doc, pl_undo_stack_peek_undo (doc->stack), FALSE);
}

gboolean
pl_document_undo (PlDocument *doc)
{
  const PlCommand *c = pl_undo_stack_peek_undo (doc->stack);
  if (doc->scene == NULL || c == NULL)
    return FALSE;
  pl_undo_stack_undo (doc->stack, doc->scene, &doc->changes);
  after_edit (doc, c, TRUE);
  return TRUE;
}

gboolean
pl_document_redo (PlDocument *doc)
{
  const PlCommand *c = pl_undo_stack_peek_redo (doc->stack);
  if (doc->scene == NULL || c == NULL)
    return FALSE;
  pl_undo_stack_redo (doc->stack, doc->scene, &doc->changes);
  after_edit (doc, c, FALSE);
  return TRUE;
}

/* ---- the PVS on a worker thread ---- */

typedef struct {
  PlDocument *doc;        /* weak: progress idles check the job id */
  PlScene    *scene;      /* a private copy */
  guint       id;
  guint64     serial;
  gint        posted;     /* last progress posted, in per mille (atomic) */
} PvsJob;

static void
pvs_job_free (gpointer data)
{
  PvsJob *job = data;
  pl_scene_free (job->scene);
  g_free (job);
}

typedef struct {
  GWeakRef doc;
  guint    id;
  double   fraction;
} PvsProgress;

static gboolean
pvs_progress_idle (gpointer data)
{
  PvsProgress *p = data;
  g_autoptr (PlDocument) doc = g_weak_ref_get (&p->doc);
  if (doc != NULL && doc->pvs_job == p->id && p->fraction > doc->pvs_progress)
    {
      doc->pvs_progress = p->fraction;
      emit_changed (doc, PL_DOCUMENT_PVS, NULL);
    }
  g_weak_ref_clear (&p->doc);
  g_free (p);
  return G_SOURCE_REMOVE;
}

/* Called on the worker thread: posts at most one update per 1%. */
static void
pvs_progress_cb (double fraction, gpointer data)
{
  PvsJob *job = data;
  gint pm = (gint) (CLAMP (fraction, 0.0, 1.0) * 1000);
  gint old = g_atomic_int_get (&job->posted);
  if (pm < old + 10 || !g_atomic_int_compare_and_exchange (&job->posted, old, pm))
    return;
  PvsProgress *p = g_new0 (PvsProgress, 1);
  g_weak_ref_init (&p->doc, job->doc);
  p->id = job->id;
  p->fraction = pm / 1000.0;
  g_idle_add_full (G_PRIORITY_DEFAULT, pvs_progress_idle, p, NULL);
}

static void
pvs_thread (GTask *task, gpointer source, gpointer task_data, GCancellable *cancellable)
{
  PvsJob *job = task_data;
  GError *error = NULL;
  PlPvs *pvs = pl_pvs_compute (job->scene, pvs_progress_cb, job, cancellable, &error);
  if (pvs == NULL)
    g_task_return_error (task, error);
  else
    g_task_return_pointer (task, pvs, (GDestroyNotify) pl_pvs_free);
}

static void
pvs_done (GObject *source, GAsyncResult *result, gpointer user_data)
{
  PlDocument *doc = PL_DOCUMENT (source);
  PvsJob *job = g_task_get_task_data (G_TASK (result));
  g_autoptr (GError) error = NULL;
  PlPvs *pvs = g_task_propagate_pointer (G_TASK (result), &error);
  if (job->id != doc->pvs_job)
    {
      /* Cancelled, or the scene was replaced meanwhile. */
      g_clear_pointer (&pvs, pl_pvs_free);
      return;
    }
  doc->pvs_job = 0;
  g_clear_object (&doc->pvs_cancel);
  if (pvs != NULL)
    {
      g_clear_pointer (&doc->pvs, pl_pvs_free);
      doc->pvs = pvs;
      doc->pvs_serial = job->serial;
      sync_culler_pvs (doc);
    }
  else if (!g_error_matches (error, G_IO_ERROR, G_IO_ERROR_CANCELLED))
    g_warning ("Computing the PVS failed: %s", error->message);
  emit_changed (doc, PL_DOCUMENT_PVS, NULL);
}

void
pl_document_compute_pvs (PlDocument *doc)
{
  if (doc->scene == NULL || doc->pvs_job != 0)
    return;
  PvsJob *job = g_new0 (PvsJob, 1);
  job->doc = doc;
  job->scene = pl_scene_copy (doc->scene);
  job->id = ++doc->pvs_jobs;
  job->serial = doc->edit_serial;
  doc->pvs_job = job->id;
  doc->pvs_progress = 0;
  doc->pvs_cancel = g_cancellable_new ();

  g_autoptr (GTask) task = g_task_new (doc, doc->pvs_cancel, pvs_done, NULL);
  g_task_set_source_tag (task, pl_document_compute_pvs);
  g_task_set_name (task, "[portolan] pvs");
  g_task_set_task_data (task, job, pvs_job_free);
  g_task_set_return_on_cancel (task, FALSE);
  g_task_run_in_thread (task, pvs_thread);
  emit_changed (doc, PL_DOCUMENT_PVS, NULL);
}

void
pl_document_cancel_pvs (PlDocument *doc)
{
  if (doc->pvs_job == 0)
    return;
  g_cancellable_cancel (doc->pvs_cancel);
  g_clear_object (&doc->pvs_cancel);
  doc->pvs_job = 0;
  doc->pvs_progress = 0;
  emit_changed (doc, PL_DOCUMENT_PVS, NULL);
}
