/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <stdio.h>
#include <string.h>
#include <errno.h>

#include "pl-egl.h"

G_DEFINE_QUARK (pl-egl-error-quark, pl_egl_error)

struct _PlEglContext {
  EGLDisplay display;
  EGLContext context;
  char      *renderer;
};

struct _PlFramebuffer {
  guint width, height;
  PlFramebufferFlags flags;
  GLuint fbo;
  GLuint color_rb, id_rb, depth_rb;
};

static gboolean
has_extension (const char *list, const char *name)
{
  if (list == NULL)
    return FALSE;
  gsize len = strlen (name);
  for (const char *p = list; (p = strstr (p, name)) != NULL; p += len)
    if ((p == list || p[-1] == ' ') && (p[len] == ' ' || p[len] == '\0'))
      return TRUE;
  return FALSE;
}

static const char *
egl_error_string (EGLint code)
{
  switch (code)
    {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error";
    }
}

/* Picks a config for a surfaceless desktop-GL context. Mesa's surfaceless
 * platform offers configs with no surface type; when none matches, a context
 * without a config (EGL_KHR_no_config_context) is just as good because we
 * only ever render into FBOs. */
static gboolean
choose_config (EGLDisplay dpy, EGLConfig *config, GError **error)
{
  static const EGLint attribs[] = {
    EGL_SURFACE_TYPE, 0,
    EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
    EGL_DEPTH_SIZE, 24,
    EGL_NONE,
  };
  EGLint n = 0;
  if (eglChooseConfig (dpy, attribs, config, 1, &n) && n > 0)
    return TRUE;
  if (has_extension (eglQueryString (dpy, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
    {
      *config = EGL_NO_CONFIG_KHR;
      return TRUE;
    }
  g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_CONFIG,
               "No EGL config for a surfaceless OpenGL context (%s)", egl_error_string (eglGetError ()));
  return FALSE;
}

PlEglContext *
pl_egl_context_new (GError **error)
{
  /* Client extensions are queried without a display (EGL 1.5 / EXT_client_extensions). */
  const char *client = eglQueryString (EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension (client, "EGL_MESA_platform_surfaceless") ||
      !has_extension (client, "EGL_EXT_platform_base"))
    {
      g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_NO_PLATFORM,
                   "EGL has no surfaceless platform (client extensions: %s)",
                   client != NULL ? client : "none");
      return NULL;
    }

  /* The EXT entry point: through libepoxy, EGL 1.5's eglGetPlatformDisplay
   * aborts here because no display exists yet to decide the EGL version. */
  EGLDisplay dpy = eglGetPlatformDisplayEXT (EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (dpy == EGL_NO_DISPLAY)
    {
      g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_DISPLAY,
                   "eglGetPlatformDisplayEXT (surfaceless) failed: %s", egl_error_string (eglGetError ()));
      return NULL;
    }
  EGLint major = 0, minor = 0;
  if (!eglInitialize (dpy, &major, &minor))
    {
      g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_DISPLAY,
                   "eglInitialize failed: %s", egl_error_string (eglGetError ()));
      return NULL;
    }
  if (!eglBindAPI (EGL_OPENGL_API))
    {
      g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_CONTEXT,
                   "eglBindAPI (EGL_OPENGL_API) failed: %s", egl_error_string (eglGetError ()));
      return NULL;
    }
  EGLConfig config;
  if (!choose_config (dpy, &config, error))
    return NULL;

  static const EGLint ctx_attribs[] = {
    EGL_CONTEXT_MAJOR_VERSION, 3,
    EGL_CONTEXT_MINOR_VERSION, 3,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
    EGL_NONE,
  };
  EGLContext ctx = eglCreateContext (dpy, config, EGL_NO_CONTEXT, ctx_attribs);
  if (ctx == EGL_NO_CONTEXT)
    {
      g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_CONTEXT,
                   "No OpenGL 3.3 core context: %s", egl_error_string (eglGetError ()));
      return NULL;
    }
  if (!eglMakeCurrent (dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
    {
      g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_CONTEXT,
                   "eglMakeCurrent (surfaceless) failed: %s", egl_error_string (eglGetError ()));
      eglDestroyContext (dpy, ctx);
      return NULL;
    }

  PlEglContext *self = g_new0 (PlEglContext, 1);
  self->display = dpy;
  self->context = ctx;
  const char *r = (const char *) glGetString (GL_RENDERER);
  self->renderer = g_strdup (r != NULL ? r : "unknown");
  g_debug ("EGL %d.%d surfaceless, GL %s on %s", major, minor,
           (const char *) glGetString (GL_VERSION), self->renderer);
  return self;
}

void
pl_egl_context_free (PlEglContext *self)
{
  if (self == NULL)
    return;
  /* Release the thread's binding first so the context is really destroyed,
   * not merely marked for deletion. The display stays initialised on
   * purpose: eglTerminate makes Mesa leak from an unloaded module. */
  if (eglGetCurrentContext () == self->context)
    eglMakeCurrent (self->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext (self->display, self->context);
  g_free (self->renderer);
  g_free (self);
}

gboolean
pl_egl_context_make_current (PlEglContext *self, GError **error)
{
  if (eglMakeCurrent (self->display, EGL_NO_SURFACE, EGL_NO_SURFACE, self->context))
    return TRUE;
  g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_CONTEXT,
               "eglMakeCurrent failed: %s", egl_error_string (eglGetError ()));
  return FALSE;
}

const char *
pl_egl_context_get_renderer (PlEglContext *self)
{
  return self->renderer;
}

/* ---- framebuffers ---- */

static void
framebuffer_delete_attachments (PlFramebuffer *fb)
{
  GLuint rbs[3] = { fb->color_rb, fb->id_rb, fb->depth_rb };
  for (guint i = 0; i < 3; i++)
    if (rbs[i] != 0)
      glDeleteRenderbuffers (1, &rbs[i]);
  fb->color_rb = fb->id_rb = fb->depth_rb = 0;
}

static GLuint
make_renderbuffer (GLenum format, guint width, guint height)
{
  GLuint rb = 0;
  glGenRenderbuffers (1, &rb);
  glBindRenderbuffer (GL_RENDERBUFFER, rb);
  glRenderbufferStorage (GL_RENDERBUFFER, format, (GLsizei) width, (GLsizei) height);
  return rb;
}

/* (Re)creates the attachments at fb->width × fb->height and checks completeness. */
static gboolean
framebuffer_allocate (PlFramebuffer *fb, GError **error)
{
  GLint max_size = 0, prev_fb = 0, prev_rb = 0;
  glGetIntegerv (GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (fb->width == 0 || fb->height == 0 || fb->width > (guint) max_size || fb->height > (guint) max_size)
    {
      g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_FRAMEBUFFER,
                   "Framebuffer size %ux%u outside 1..%d", fb->width, fb->height, max_size);
      return FALSE;
    }
  glGetIntegerv (GL_FRAMEBUFFER_BINDING, &prev_fb);
  glGetIntegerv (GL_RENDERBUFFER_BINDING, &prev_rb);
  framebuffer_delete_attachments (fb);
  glBindFramebuffer (GL_FRAMEBUFFER, fb->fbo);
  GLenum next = GL_COLOR_ATTACHMENT0;
  if (fb->flags & PL_FRAMEBUFFER_COLOR)
    {
      fb->color_rb = make_renderbuffer (GL_RGBA8, fb->width, fb->height);
      glFramebufferRenderbuffer (GL_FRAMEBUFFER, next++, GL_RENDERBUFFER, fb->color_rb);
    }
  if (fb->flags & PL_FRAMEBUFFER_ID)
    {
      fb->id_rb = make_renderbuffer (GL_R32UI, fb->width, fb->height);
      glFramebufferRenderbuffer (GL_FRAMEBUFFER, next++, GL_RENDERBUFFER, fb->id_rb);
    }
  fb->depth_rb = make_renderbuffer (GL_DEPTH_COMPONENT24, fb->width, fb->height);
  glFramebufferRenderbuffer (GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, fb->depth_rb);
  GLenum status = glCheckFramebufferStatus (GL_FRAMEBUFFER);
  glBindFramebuffer (GL_FRAMEBUFFER, (GLuint) prev_fb);
  glBindRenderbuffer (GL_RENDERBUFFER, (GLuint) prev_rb);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    {
      g_set_error (error, PL_EGL_ERROR, PL_EGL_ERROR_FRAMEBUFFER,
                   "Framebuffer %ux%u incomplete (status 0x%04x)", fb->width, fb->height, status);
      return FALSE;
    }
  return TRUE;
}

PlFramebuffer *
pl_framebuffer_new (guint width, guint height, PlFramebufferFlags flags, GError **error)
{
  g_return_val_if_fail ((flags & (PL_FRAMEBUFFER_COLOR | PL_FRAMEBUFFER_ID)) != 0, NULL);
  PlFramebuffer *fb = g_new0 (PlFramebuffer, 1);
  fb->width = width;
  fb->height = height;
  fb->flags = flags;
  glGenFramebuffers (1, &fb->fbo);
  if (!framebuffer_allocate (fb, error))
    {
      pl_framebuffer_free (fb);
      return NULL;
    }
  return fb;
}

void
pl_framebuffer_free (PlFramebuffer *fb)
{
  if (fb == NULL)
    return;
  framebuffer_delete_attachments (fb);
  if (fb->fbo != 0)
    glDeleteFramebuffers (1, &fb->fbo);
  g_free (fb);
}

gboolean
pl_framebuffer_resize (PlFramebuffer *fb, guint width, guint height, GError **error)
{
  if (fb->width == width && fb->height == height)
    return TRUE;
  fb->width = width;
  fb->height = height;
  return framebuffer_allocate (fb, error);
}

guint pl_framebuffer_get_width (const PlFramebuffer *fb) { return fb->width; }
guint pl_framebuffer_get_height (const PlFramebuffer *fb) { return fb->height; }
PlFramebufferFlags pl_framebuffer_get_flags (const PlFramebuffer *fb) { return fb->flags; }
guint pl_framebuffer_get_gl_name (const PlFramebuffer *fb) { return fb->fbo; }

void
pl_framebuffer_bind (PlFramebuffer *fb)
{
  static const GLenum bufs[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
  glBindFramebuffer (GL_FRAMEBUFFER, fb->fbo);
  GLsizei n = ((fb->flags & PL_FRAMEBUFFER_COLOR) ? 1 : 0) + ((fb->flags & PL_FRAMEBUFFER_ID) ? 1 : 0);
  glDrawBuffers (n, bufs);
  glViewport (0, 0, (GLsizei) fb->width, (GLsizei) fb->height);
}

/* Reads one attachment with tight packing and flips it to image order. */
static void
read_attachment (PlFramebuffer *fb, GLenum attachment, GLenum format, GLenum type,
                 gsize pixel_bytes, void *out)
{
  GLint prev_read = 0, prev_pack_buffer = 0, prev_align = 4;
  glGetIntegerv (GL_READ_FRAMEBUFFER_BINDING, &prev_read);
  glGetIntegerv (GL_PIXEL_PACK_BUFFER_BINDING, &prev_pack_buffer);
  glGetIntegerv (GL_PACK_ALIGNMENT, &prev_align);
  glBindFramebuffer (GL_READ_FRAMEBUFFER, fb->fbo);
  glBindBuffer (GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei (GL_PACK_ALIGNMENT, 1);
  glReadBuffer (attachment);
  glReadPixels (0, 0, (GLsizei) fb->width, (GLsizei) fb->height, format, type, out);
  glPixelStorei (GL_PACK_ALIGNMENT, prev_align);
  glBindBuffer (GL_PIXEL_PACK_BUFFER, (GLuint) prev_pack_buffer);
  glBindFramebuffer (GL_READ_FRAMEBUFFER, (GLuint) prev_read);

  /* GL's first row is the bottom one. */
  gsize stride = fb->width * pixel_bytes;
  g_autofree guint8 *tmp = g_malloc (stride);
  guint8 *rows = out;
  for (guint y = 0; y < fb->height / 2; y++)
    {
      guint8 *a = rows + y * stride, *b = rows + (fb->height - 1 - y) * stride;
      memcpy (tmp, a, stride);
      memcpy (a, b, stride);
      memcpy (b, tmp, stride);
    }
}

gboolean
pl_framebuffer_read_rgba (PlFramebuffer *fb, guint8 *rgba)
{
  if (!(fb->flags & PL_FRAMEBUFFER_COLOR))
    return FALSE;
  read_attachment (fb, GL_COLOR_ATTACHMENT0, GL_RGBA, GL_UNSIGNED_BYTE, 4, rgba);
  return TRUE;
}

gboolean
pl_framebuffer_read_ids (PlFramebuffer *fb, guint32 *ids)
{
  if (!(fb->flags & PL_FRAMEBUFFER_ID))
    return FALSE;
  GLenum att = (fb->flags & PL_FRAMEBUFFER_COLOR) ? GL_COLOR_ATTACHMENT1 : GL_COLOR_ATTACHMENT0;
  read_attachment (fb, att, GL_RED_INTEGER, GL_UNSIGNED_INT, 4, ids);
  return TRUE;
}

gboolean
pl_write_ppm (const char *path, const guint8 *rgba, guint width, guint height, GError **error)
{
  g_autoptr (GString) s = g_string_sized_new (width * height * 3 + 32);
  g_string_append_printf (s, "P6\n%u %u\n255\n", width, height);
  for (gsize i = 0; i < (gsize) width * height; i++)
    g_string_append_len (s, (const char *) rgba + i * 4, 3);
  return g_file_set_contents (path, s->str, (gssize) s->len, error);
}
