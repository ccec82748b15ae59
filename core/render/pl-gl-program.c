/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <gio/gio.h>
#include <math.h>
#include <string.h>

#include "pl-render-private.h"
#include "pl-render-resources.h"
#include "pl-reference.h"

#define SHADER_PREFIX "/org/portolan/render/shaders/"

G_DEFINE_QUARK (pl-render-error-quark, pl_render_error)

/* Checks that a context is current and is desktop OpenGL 3.3 core or newer
 * (a GtkGLArea may hand out GLES or an old compatibility context). */
gboolean
pl_gl_check_context (GError **error)
{
  const char *version = (const char *) glGetString (GL_VERSION);
  if (version == NULL)
    {
      g_set_error (error, PL_RENDER_ERROR, PL_RENDER_ERROR_GL_VERSION, "No current OpenGL context");
      return FALSE;
    }
  if (!epoxy_is_desktop_gl () || epoxy_gl_version () < 33)
    {
      g_set_error (error, PL_RENDER_ERROR, PL_RENDER_ERROR_GL_VERSION,
                   "OpenGL 3.3 core is required, the context offers \"%s\"", version);
      return FALSE;
    }
  return TRUE;
}

/* Loads a GLSL source from the GResource. Referencing pl_render_get_resource()
 * keeps the resource object (and its registering constructor) in programs
 * that link the static library. */
static GBytes *
load_source (const char *name, GError **error)
{
  (void) pl_render_get_resource ();
  g_autofree char *path = g_strconcat (SHADER_PREFIX, name, NULL);
  g_autoptr (GError) local = NULL;
  GBytes *bytes = g_resources_lookup_data (path, G_RESOURCE_LOOKUP_FLAGS_NONE, &local);
  if (bytes == NULL)
    g_set_error (error, PL_RENDER_ERROR, PL_RENDER_ERROR_RESOURCE,
                 "Shader %s missing from the resources: %s", path, local->message);
  return bytes;
}

static GLuint
compile (GLenum type, const char *name, const char *src, gsize len, GError **error)
{
  GLint glen = (GLint) len;
  GLuint sh = glCreateShader (type);
  glShaderSource (sh, 1, &src, &glen);
  glCompileShader (sh);
  GLint ok = GL_FALSE;
  glGetShaderiv (sh, GL_COMPILE_STATUS, &ok);
  if (!ok)
    {
      GLint log_len = 0;
      glGetShaderiv (sh, GL_INFO_LOG_LENGTH, &log_len);
      g_autofree char *log = g_malloc0 ((gsize) MAX (log_len, 1) + 1);
      glGetShaderInfoLog (sh, MAX (log_len, 1), NULL, log);
      g_set_error (error, PL_RENDER_ERROR, PL_RENDER_ERROR_SHADER,
                   "Compiling shader %s failed: %s", name, g_strstrip (log));
      glDeleteShader (sh);
      return 0;
    }
  return sh;
}

/* Compiles and links a program from GLSL sources (`*_name` only label the
 * messages); 0 with the driver's info log in `error` on failure, with
 * nothing left allocated. */
GLuint
pl_gl_program_from_source (const char *vertex_name, const char *vertex_src,
                           const char *fragment_name, const char *fragment_src, GError **error)
{
  GLuint vs = compile (GL_VERTEX_SHADER, vertex_name, vertex_src, strlen (vertex_src), error);
  if (vs == 0)
    return 0;
  GLuint fs = compile (GL_FRAGMENT_SHADER, fragment_name, fragment_src, strlen (fragment_src), error);
  if (fs == 0)
    {
      glDeleteShader (vs);
      return 0;
    }
  GLuint prog = glCreateProgram ();
  glAttachShader (prog, vs);
  glAttachShader (prog, fs);
  glLinkProgram (prog);
  /* Flagged for deletion; they go when the program does. */
  glDetachShader (prog, vs);
  glDetachShader (prog, fs);
  glDeleteShader (vs);
  glDeleteShader (fs);
  GLint ok = GL_FALSE;
  glGetProgramiv (prog, GL_LINK_STATUS, &ok);
  if (!ok)
    {
      GLint log_len = 0;
      glGetProgramiv (prog, GL_INFO_LOG_LENGTH, &log_len);
      g_autofree char *log = g_malloc0 ((gsize) MAX (log_len, 1) + 1);
      glGetProgramInfoLog (prog, MAX (log_len, 1), NULL, log);
      g_set_error (error, PL_RENDER_ERROR, PL_RENDER_ERROR_SHADER,
                   "Linking %s + %s failed: %s", vertex_name, fragment_name, g_strstrip (log));
      glDeleteProgram (prog);
      return 0;
    }
  return prog;
}

/* `src` with `defines` inserted after its first line (the #version line,
 * which GLSL wants first). A NULL `defines` copies the source. */
static char *
with_defines (const char *src, const char *defines)
{
  if (defines == NULL)
    return g_strdup (src);
  const char *nl = strchr (src, '\n');
  gsize head = nl != NULL ? (gsize) (nl - src) + 1 : strlen (src);
  return g_strdup_printf ("%.*s%s\n%s", (int) head, src, defines, src + head);
}

/* The same from two shaders of the GResource. The sources are NUL-terminated
 * there (glib-compile-resources adds the terminator). */
GLuint
pl_gl_program_new_with_defines (const char *vertex, const char *fragment, const char *defines, GError **error)
{
  g_autoptr (GBytes) vs = load_source (vertex, error);
  if (vs == NULL)
    return 0;
  g_autoptr (GBytes) fs = load_source (fragment, error);
  if (fs == NULL)
    return 0;
  g_autofree char *vsrc = with_defines (g_bytes_get_data (vs, NULL), defines);
  g_autofree char *fsrc = with_defines (g_bytes_get_data (fs, NULL), defines);
  return pl_gl_program_from_source (vertex, vsrc, fragment, fsrc, error);
}

GLuint
pl_gl_program_new (const char *vertex, const char *fragment, GError **error)
{
  return pl_gl_program_new_with_defines (vertex, fragment, NULL, error);
}

gboolean
pl_scene_program_init (PlSceneProgram *p, const char *vertex, gboolean lightmap, GError **error)
{
  memset (p, 0, sizeof *p);
  p->program = pl_gl_program_new_with_defines (vertex, "scene.frag.glsl",
                                               lightmap ? "#define PL_LIGHTMAP 1" : NULL, error);
  if (p->program == 0)
    return FALSE;
  p->u_view_proj = glGetUniformLocation (p->program, "u_view_proj");
  p->u_eye = glGetUniformLocation (p->program, "u_eye");
  p->u_ambient = glGetUniformLocation (p->program, "u_ambient");
  p->u_headlight = glGetUniformLocation (p->program, "u_headlight");
  p->u_specular = glGetUniformLocation (p->program, "u_specular");
  p->u_range = glGetUniformLocation (p->program, "u_range");
  p->u_n_lights = glGetUniformLocation (p->program, "u_n_lights");
  p->u_light_pos = glGetUniformLocation (p->program, "u_light_pos");
  p->u_light_color = glGetUniformLocation (p->program, "u_light_color");
  p->u_light_z = glGetUniformLocation (p->program, "u_light_z");
  p->u_lightmap = glGetUniformLocation (p->program, "u_lightmap");
  if (p->u_lightmap >= 0)
    {
      /* The atlas always sits on texture unit 0. */
      glUseProgram (p->program);
      glUniform1i (p->u_lightmap, 0);
      glUseProgram (0);
    }
  return TRUE;
}

void
pl_scene_program_clear (PlSceneProgram *p)
{
  if (p->program != 0)
    glDeleteProgram (p->program);
  memset (p, 0, sizeof *p);
}

/* ---- camera (convention in pl-renderer.h and core/pl-wedge.h) ---- */

static void
view_matrix_d (const PlView *v, double m[16])
{
  double cy = cos (v->yaw), sy = sin (v->yaw), cp = cos (v->pitch), sp = sin (v->pitch);
  double f[3] = { cp * cy, cp * sy, sp };
  double r[3] = { sy, -cy, 0 };
  double u[3] = { -sp * cy, -sp * sy, cp };
  double e[3] = { v->eye.x, v->eye.y, v->eye.z };
  /* Rows: right, up, -forward (GL looks down -z). Column-major storage. */
  for (int c = 0; c < 3; c++)
    {
      m[c * 4 + 0] = r[c];
      m[c * 4 + 1] = u[c];
      m[c * 4 + 2] = -f[c];
      m[c * 4 + 3] = 0;
    }
  m[12] = -(r[0] * e[0] + r[1] * e[1] + r[2] * e[2]);
  m[13] = -(u[0] * e[0] + u[1] * e[1] + u[2] * e[2]);
  m[14] = (f[0] * e[0] + f[1] * e[1] + f[2] * e[2]);
  m[15] = 1;
}

static void
projection_matrix_d (const PlView *v, double m[16])
{
  double fov = CLAMP (v->fov, 1e-6, G_PI - 1e-6);
  double aspect = v->aspect > 0 ? v->aspect : 1.0;
  double n = v->near > 0 ? v->near : 0.05;
  double f = v->far > n ? v->far : n * 1000.0;
  /* Horizontal fov: x scale 1/tan(fov/2); vertical fov 2 atan (tan (fov/2) / aspect). */
  double sx = 1.0 / tan (fov / 2);
  double sy = sx * aspect;
  memset (m, 0, 16 * sizeof (double));
  m[0] = sx;
  m[5] = sy;
  m[10] = (f + n) / (n - f);
  m[11] = -1;
  m[14] = 2 * f * n / (n - f);
}

void
pl_view_matrix (const PlView *view, float out[16])
{
  double m[16];
  view_matrix_d (view, m);
  for (int i = 0; i < 16; i++)
    out[i] = (float) m[i];
}

void
pl_projection_matrix (const PlView *view, float out[16])
{
  double m[16];
  projection_matrix_d (view, m);
  for (int i = 0; i < 16; i++)
    out[i] = (float) m[i];
}

/* The product is formed in double and rounded once, so every pass that uses
 * it (scene, reflection, ID) transforms vertices identically. */
void
pl_view_proj_matrix (const PlView *view, float out[16])
{
  double v[16], p[16];
  view_matrix_d (view, v);
  projection_matrix_d (view, p);
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++)
      {
        double s = 0;
        for (int k = 0; k < 4; k++)
          s += p[k * 4 + r] * v[c * 4 + k];
        out[c * 4 + r] = (float) s;
      }
}

void
pl_view_from_path (PlView *view, const PlScene *scene, const PlPath *path, guint frame,
                   guint width, guint height)
{
  pl_reference_path_view (scene, path, frame, view);
  view->aspect = height > 0 ? (double) width / height : 1.0;
}
