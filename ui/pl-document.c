/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-document.c: the document object, its scene and model, files and edits.
 * The PVS worker is in pl-document-pvs.c, autosave in pl-document-recovery.c. */
#define G_LOG_DOMAIN "pl-document"
#include "config.h"

#include <string.h>

#include <glib/gi18n.h>

#include "pl-document-private.h"
#include "pl-scene-io.h"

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

void
_pl_document_emit_changed (PlDocument *doc, PlDocumentChange flags, const PlChanges *changes)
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
void
_pl_document_sync_culler_pvs (PlDocument *doc)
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
  _pl_document_sync_culler_pvs (doc);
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
    _pl_document_schedule_autosave (doc);

  /* Views drop every pointer into the old scene during the emission. */
  _pl_document_emit_changed (doc, PL_DOCUMENT_SCENE | PL_DOCUMENT_MODEL | PL_DOCUMENT_PVS, NULL);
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
      _pl_document_emit_changed (doc, flags, ch);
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
      _pl_document_emit_changed (doc, flags, ch);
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
    _pl_document_schedule_autosave (doc);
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
