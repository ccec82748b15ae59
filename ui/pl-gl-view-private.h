/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-gl-view-private.h: the 3D view's struct, shared by pl-gl-view.c (the
 * object, the document, GL) and pl-gl-view-input.c (camera, input, tour). */
#pragma once

#include "pl-gl-view.h"
#include "pl-walk.h"

G_BEGIN_DECLS

#define DEFAULT_FOV   (70.0 * G_PI / 180.0)

struct _PlGlView {
  GtkGLArea     parent_instance;

  PlDocument   *doc;
  gulong        changed_id;
  PlRenderer   *renderer;
  guint         renderer_generation;
  PlRenderOptions options;
  gboolean      options_dirty;
  GArray       *pending_objects;   /* guint: model blocks to re-upload */
  GArray       *pending_doors;
  GArray       *pending_frames;    /* PlGlFrame: rendered, not yet handed to "frame" */
  guint         frames_idle;

  PlCullMethod  method;
  char         *tool;
  gboolean      benchmark;         /* glFinish() after each frame, timed */
  char         *gl_renderer;
  PlVisibleSet  set;
  gboolean      have_set;
  PlGlFrame     frame;
  guint         frame_count;
  gint64        last_frame_us;

  /* Camera */
  PlWalker      walker;
  gboolean      placed;
  double        yaw, pitch, fov;
  PlVec3        tour_eye;          /* the eye while the tour plays */

  /* Input */
  guint         keys;
  gboolean      running;
  guint         tick_id;
  gint64        last_tick_us;
  double        drag_yaw, drag_pitch;
  gboolean      dragged;

  /* Tour */
  gboolean      playing;
  gint64        tour_start_us;
  gint          tour_frame;
  double        tour_speed;        /* 1: real time */
};

/* Emitted and notified by pl-gl-view.c, which owns the signals and properties. */
void _pl_gl_view_emit_view_changed (PlGlView *self);
void _pl_gl_view_notify_playing    (PlGlView *self);
/* The camera moved or turned: render, and tell "view-changed" listeners. */
void _pl_gl_view_camera_changed    (PlGlView *self);
/* Adds the key, focus, drag, click and scroll controllers. */
void _pl_gl_view_init_input        (PlGlView *self);

G_END_DECLS
