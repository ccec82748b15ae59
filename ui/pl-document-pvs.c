/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-document-pvs.c: computing the PVS on a worker thread (GTask) on a copy
 * of the scene, with progress and cancellation (pl-document.h). */
#define G_LOG_DOMAIN "pl-document"
#include "config.h"

#include "pl-document-private.h"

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
      _pl_document_emit_changed (doc, PL_DOCUMENT_PVS, NULL);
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
      _pl_document_sync_culler_pvs (doc);
    }
  else if (!g_error_matches (error, G_IO_ERROR, G_IO_ERROR_CANCELLED))
    g_warning ("Computing the PVS failed: %s", error->message);
  _pl_document_emit_changed (doc, PL_DOCUMENT_PVS, NULL);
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
  _pl_document_emit_changed (doc, PL_DOCUMENT_PVS, NULL);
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
  _pl_document_emit_changed (doc, PL_DOCUMENT_PVS, NULL);
}
