/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-document-recovery.c: the autosave to a recovery file and finding it
 * again after a session that did not end cleanly (pl-document.h). */
#define G_LOG_DOMAIN "pl-document"
#include "config.h"

#include <errno.h>

#include <glib/gi18n.h>
#include <glib/gstdio.h>

#include "pl-document-private.h"
#include "pl-scene-io.h"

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

void
_pl_document_schedule_autosave (PlDocument *doc)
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
    _pl_document_schedule_autosave (doc);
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
