/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-gl-view.c: the 3D view as an object: its document, its GL resources
 * and the frames it renders. Camera and input are in pl-gl-view-input.c. */
#define G_LOG_DOMAIN "pl-gl-view"
#include "config.h"

#include <epoxy/gl.h>

#include "pl-gl-view-private.h"

G_DEFINE_FINAL_TYPE (PlGlView, pl_gl_view, GTK_TYPE_GL_AREA)

enum { PROP_0, PROP_PLAYING, N_PROPS };
static GParamSpec *props[N_PROPS];

enum { SIGNAL_VIEW_CHANGED, SIGNAL_FRAME, N_SIGNALS };
static guint signals[N_SIGNALS];

void
_pl_gl_view_emit_view_changed (PlGlView *self)
{
  g_signal_emit (self, signals[SIGNAL_VIEW_CHANGED], 0);
}

void
_pl_gl_view_notify_playing (PlGlView *self)
{
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_PLAYING]);
}

/* ---- document ---- */

static void
on_document_changed (PlDocument *doc, guint flags, gpointer changes_ptr, gpointer data)
{
  PlGlView *self = data;
  const PlChanges *changes = changes_ptr;
  if (flags & PL_DOCUMENT_MODEL)
    {
      g_array_set_size (self->pending_objects, 0);
      g_array_set_size (self->pending_doors, 0);
    }
  else if (changes != NULL)
    {
      if (flags & PL_DOCUMENT_OBJECTS)
        g_array_append_vals (self->pending_objects, changes->objects.v, changes->objects.n);
      if (flags & PL_DOCUMENT_DOORS)
        g_array_append_vals (self->pending_doors, changes->openings.v, changes->openings.n);
    }
  if (flags & PL_DOCUMENT_SCENE)
    {
      pl_gl_view_set_playing (self, FALSE);
      self->have_set = FALSE;
      self->fov = DEFAULT_FOV;
      pl_gl_view_reset_camera (self);
    }
  gtk_gl_area_queue_render (GTK_GL_AREA (self));
}

void
pl_gl_view_set_document (PlGlView *self, PlDocument *doc)
{
  if (self->doc == doc)
    return;
  if (self->doc)
    g_clear_signal_handler (&self->changed_id, self->doc);
  g_set_object (&self->doc, doc);
  if (doc)
    self->changed_id = g_signal_connect_object (doc, "changed", G_CALLBACK (on_document_changed), self, 0);
  self->renderer_generation = G_MAXUINT;   /* rebuild on the next frame */
  on_document_changed (doc, PL_DOCUMENT_SCENE | PL_DOCUMENT_MODEL, NULL, self);
}

PlDocument *
pl_gl_view_get_document (PlGlView *self)
{
  return self->doc;
}

void
pl_gl_view_set_method (PlGlView *self, PlCullMethod method)
{
  if (method == self->method || method >= PL_CULL_N_METHODS)
    return;
  self->method = method;
  gtk_gl_area_queue_render (GTK_GL_AREA (self));
}

PlCullMethod pl_gl_view_get_method (PlGlView *self) { return self->method; }

void
pl_gl_view_set_lighting (PlGlView *self, PlLightingPath lighting)
{
  if (self->options.lighting == lighting)
    return;
  self->options.lighting = lighting;
  self->options_dirty = TRUE;
  gtk_gl_area_queue_render (GTK_GL_AREA (self));
}

void
pl_gl_view_set_illumination (PlGlView *self, gboolean textures)
{
  if (self->options.shadow_maps == textures && self->options.floor_reflection == textures)
    return;
  self->options.shadow_maps = self->options.floor_reflection = textures;
  self->options_dirty = TRUE;
  gtk_gl_area_queue_render (GTK_GL_AREA (self));
}

void
pl_gl_view_set_tool (PlGlView *self, const char *tool)
{
  g_free (self->tool);
  self->tool = g_strdup (tool ? tool : "select");
  gtk_widget_set_cursor_from_name (GTK_WIDGET (self), g_strcmp0 (self->tool, "select") == 0 ? NULL : "crosshair");
}

void
pl_gl_view_set_benchmark (PlGlView *self, gboolean benchmark)
{
  self->benchmark = !!benchmark;
}

const char *pl_gl_view_get_gl_renderer (PlGlView *self) { return self->gl_renderer; }

const PlVisibleSet *pl_gl_view_get_visible_set (PlGlView *self) { return self->have_set ? &self->set : NULL; }
const PlGlFrame *pl_gl_view_get_last_frame (PlGlView *self) { return self->frame_count ? &self->frame : NULL; }
guint pl_gl_view_get_frame_count (PlGlView *self) { return self->frame_count; }

/* ---- GL ---- */

static gboolean
emit_frames (gpointer data)
{
  PlGlView *self = data;
  self->frames_idle = 0;
  /* Steal the queue: a handler may cause another frame meanwhile. */
  GArray *frames = self->pending_frames;
  self->pending_frames = g_array_new (FALSE, FALSE, sizeof (PlGlFrame));
  for (guint i = 0; i < frames->len; i++)
    g_signal_emit (self, signals[SIGNAL_FRAME], 0, &g_array_index (frames, PlGlFrame, i));
  g_array_unref (frames);
  return G_SOURCE_REMOVE;
}

/* Makes the renderer match the document's model; FALSE when there is nothing
 * to draw or the renderer cannot be made (the area then shows the error). */
static gboolean
ensure_renderer (PlGlView *self)
{
  GtkGLArea *area = GTK_GL_AREA (self);
  PlModel *model = self->doc ? pl_document_get_model (self->doc) : NULL;
  if (model == NULL)
    {
      g_clear_pointer (&self->renderer, pl_renderer_free);
      return FALSE;
    }
  if (self->renderer != NULL && self->renderer_generation == pl_document_get_generation (self->doc))
    return TRUE;
  /* The old renderer's scene and model may be gone: it only deletes GL names. */
  g_clear_pointer (&self->renderer, pl_renderer_free);
  g_array_set_size (self->pending_objects, 0);
  g_array_set_size (self->pending_doors, 0);
  g_autoptr (GError) error = NULL;
  self->renderer = pl_renderer_new (pl_document_get_scene (self->doc), model, &self->options, &error);
  if (self->renderer == NULL)
    {
      gtk_gl_area_set_error (area, error);
      return FALSE;
    }
  self->renderer_generation = pl_document_get_generation (self->doc);
  self->options_dirty = FALSE;
  return TRUE;
}

static void
pl_gl_view_realize (GtkWidget *widget)
{
  PlGlView *self = PL_GL_VIEW (widget);
  GTK_WIDGET_CLASS (pl_gl_view_parent_class)->realize (widget);
  gtk_gl_area_make_current (GTK_GL_AREA (self));
  if (gtk_gl_area_get_error (GTK_GL_AREA (self)) != NULL)
    return;
  g_free (self->gl_renderer);
  self->gl_renderer = g_strdup ((const char *) glGetString (GL_RENDERER));
  ensure_renderer (self);
}

static void
pl_gl_view_unrealize (GtkWidget *widget)
{
  PlGlView *self = PL_GL_VIEW (widget);
  gtk_gl_area_make_current (GTK_GL_AREA (self));
  if (gtk_gl_area_get_error (GTK_GL_AREA (self)) == NULL)
    g_clear_pointer (&self->renderer, pl_renderer_free);
  self->renderer_generation = G_MAXUINT;
  GTK_WIDGET_CLASS (pl_gl_view_parent_class)->unrealize (widget);
}

/* In a window GTK draws in software the frame is shown as read back
 * (pl-gl-view-readback.c): the area's own node, with its GL texture, is
 * made (so the area renders) and dropped. */
static void
pl_gl_view_snapshot (GtkWidget *widget, GtkSnapshot *snapshot)
{
  PlGlView *self = PL_GL_VIEW (widget);
  self->readback = self->readback_allowed && _pl_gl_view_window_is_software (self);
  if (!self->readback)
    {
      _pl_gl_view_drop_read_back (self);
      GTK_WIDGET_CLASS (pl_gl_view_parent_class)->snapshot (widget, snapshot);
      return;
    }
  GtkSnapshot *inner = gtk_snapshot_new ();
  GTK_WIDGET_CLASS (pl_gl_view_parent_class)->snapshot (widget, inner);
  GskRenderNode *node = gtk_snapshot_free_to_node (inner);
  if (!_pl_gl_view_append_read_back (self, snapshot) && node != NULL)
    gtk_snapshot_append_node (snapshot, node);
  g_clear_pointer (&node, gsk_render_node_unref);
}

static gboolean
pl_gl_view_render (GtkGLArea *area, GdkGLContext *context)
{
  PlGlView *self = PL_GL_VIEW (area);
  if (gtk_gl_area_get_error (area) != NULL)
    return FALSE;
  int scale = gtk_widget_get_scale_factor (GTK_WIDGET (self));
  guint w = (guint) MAX (gtk_widget_get_width (GTK_WIDGET (self)) * scale, 1);
  guint h = (guint) MAX (gtk_widget_get_height (GTK_WIDGET (self)) * scale, 1);
  PlCuller *culler = self->doc ? pl_document_get_culler (self->doc) : NULL;

  if (!ensure_renderer (self) || culler == NULL || !self->placed)
    {
      const float *c = self->options.clear_color;
      glClearColor (c[0], c[1], c[2], c[3]);
      glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      _pl_gl_view_drop_read_back (self);
      return TRUE;
    }
  for (guint i = 0; i < self->pending_objects->len; i++)
    pl_renderer_update_object (self->renderer, g_array_index (self->pending_objects, guint, i));
  for (guint i = 0; i < self->pending_doors->len; i++)
    pl_renderer_update_door (self->renderer, g_array_index (self->pending_doors, guint, i));
  g_array_set_size (self->pending_objects, 0);
  g_array_set_size (self->pending_doors, 0);
  if (self->options_dirty)
    {
      pl_renderer_set_options (self->renderer, &self->options);
      self->options_dirty = FALSE;
    }

  PlView view;
  pl_gl_view_get_view (self, &view);
  gint64 t0 = g_get_monotonic_time ();
  /* Every method, "none" included, goes through the culler: what is drawn is
   * exactly the set it returns. */
  pl_culler_run (culler, self->method, &view, &self->set, NULL);
  self->have_set = TRUE;
  PlRenderStats rstats;
  pl_renderer_draw (self->renderer, &view, &self->set, w, h, &rstats);
  gint64 t1 = g_get_monotonic_time ();
  gint64 t2 = t1;
  if (self->benchmark)
    {
      /* Only when measuring: the frame's GL work, done before GTK composites it. */
      glFinish ();
    }
  if (self->readback)
    _pl_gl_view_read_back (self, (int) w, (int) h);
  if (self->benchmark)
    t2 = g_get_monotonic_time ();

  self->frame.method = self->method;
  self->frame.cull = self->set.stats;
  self->frame.render = rstats;
  self->frame.cpu_ns = (guint64) (t1 - t0) * 1000;
  self->frame.finish_ns = (guint64) (t2 - t1) * 1000;
  self->frame.end_us = t2;
  self->frame.interval_ms = self->last_frame_us > 0 ? (t0 - self->last_frame_us) / 1000.0 : 0.0;
  self->frame.tour_frame = self->playing ? self->tour_frame : -1;
  self->frame.storey = view.storey;
  self->last_frame_us = t0;
  self->frame_count++;
  self->frame.serial = self->frame_count;
  /* Handlers change widgets (labels, plots): not while GTK paints, so the
   * frames are handed out right after, in order. */
  g_array_append_val (self->pending_frames, self->frame);
  if (self->frames_idle == 0)
    self->frames_idle = g_idle_add_full (G_PRIORITY_DEFAULT, emit_frames, self, NULL);
  return TRUE;
}

/* ---- object ---- */

static void
pl_gl_view_dispose (GObject *object)
{
  PlGlView *self = PL_GL_VIEW (object);
  if (self->doc)
    g_clear_signal_handler (&self->changed_id, self->doc);
  g_clear_object (&self->doc);
  g_clear_handle_id (&self->frames_idle, g_source_remove);
  G_OBJECT_CLASS (pl_gl_view_parent_class)->dispose (object);
}

static void
pl_gl_view_finalize (GObject *object)
{
  PlGlView *self = PL_GL_VIEW (object);
  pl_visible_set_clear (&self->set);
  g_array_unref (self->pending_objects);
  g_array_unref (self->pending_doors);
  g_array_unref (self->pending_frames);
  g_free (self->tool);
  g_free (self->gl_renderer);
  _pl_gl_view_clear_read_back (self);
  G_OBJECT_CLASS (pl_gl_view_parent_class)->finalize (object);
}

static void
pl_gl_view_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  PlGlView *self = PL_GL_VIEW (object);
  switch (prop_id)
    {
    case PROP_PLAYING: g_value_set_boolean (value, self->playing); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
pl_gl_view_set_property (GObject *object, guint prop_id, const GValue *value, GParamSpec *pspec)
{
  PlGlView *self = PL_GL_VIEW (object);
  switch (prop_id)
    {
    case PROP_PLAYING: pl_gl_view_set_playing (self, g_value_get_boolean (value)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
pl_gl_view_class_init (PlGlViewClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  GtkGLAreaClass *area_class = GTK_GL_AREA_CLASS (klass);

  object_class->dispose = pl_gl_view_dispose;
  object_class->finalize = pl_gl_view_finalize;
  object_class->get_property = pl_gl_view_get_property;
  object_class->set_property = pl_gl_view_set_property;
  widget_class->realize = pl_gl_view_realize;
  widget_class->unrealize = pl_gl_view_unrealize;
  widget_class->snapshot = pl_gl_view_snapshot;
  area_class->render = pl_gl_view_render;

  props[PROP_PLAYING] = g_param_spec_boolean ("playing", NULL, NULL, FALSE,
                                              G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, props);

  /* The camera moved or turned. */
  signals[SIGNAL_VIEW_CHANGED] = g_signal_new ("view-changed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST,
                                               0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  /* A frame was rendered; the argument is a const PlGlFrame *, valid during
   * the emission. Emitted from an idle right after GTK has painted (every
   * frame, in order), so handlers may change widgets. */
  signals[SIGNAL_FRAME] = g_signal_new ("frame", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST,
                                        0, NULL, NULL, NULL, G_TYPE_NONE, 1, G_TYPE_POINTER);
  gtk_widget_class_set_css_name (widget_class, "plglview");
  gtk_widget_class_set_accessible_role (widget_class, GTK_ACCESSIBLE_ROLE_IMG);
}

static void
pl_gl_view_init (PlGlView *self)
{
  self->readback_allowed = TRUE;
  GtkWidget *widget = GTK_WIDGET (self);
  GtkGLArea *area = GTK_GL_AREA (self);
  gtk_gl_area_set_required_version (area, 3, 3);
  gtk_gl_area_set_has_depth_buffer (area, TRUE);
  gtk_widget_set_focusable (widget, TRUE);
  gtk_widget_set_hexpand (widget, TRUE);
  gtk_widget_set_vexpand (widget, TRUE);

  self->pending_objects = g_array_new (FALSE, FALSE, sizeof (guint));
  self->pending_doors = g_array_new (FALSE, FALSE, sizeof (guint));
  self->pending_frames = g_array_new (FALSE, FALSE, sizeof (PlGlFrame));
  pl_render_options_init (&self->options);
  self->method = PL_CULL_DV_OBJECT;
  self->tool = g_strdup ("select");
  self->fov = DEFAULT_FOV;
  self->tour_frame = -1;
  self->tour_speed = 1.0;
  self->renderer_generation = G_MAXUINT;

  _pl_gl_view_init_input (self);
}

GtkWidget *
pl_gl_view_new (void)
{
  return g_object_new (PL_TYPE_GL_VIEW, NULL);
}
