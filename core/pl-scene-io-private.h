/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-scene-io-private.h: the typed JSON reader behind the scene and path
 * loaders. Internal to core.
 *
 * A PlJsonReader carries the JSON path of the value being read ("cells[3]")
 * and the first error. Every getter takes the parent's value (NULL when the
 * field is absent) and the field's name, which extends the path in messages
 * (NULL: the value itself, as for array elements). They return FALSE after
 * recording an error; later errors are ignored, so a caller may chain them
 * with &&. Numbers are always finite with magnitude <= PL_SCENE_MAX_COORD. */
#pragma once

#include <cjson/cJSON.h>

#include "pl-scene.h"

G_BEGIN_DECLS

typedef struct {
  char    path[256];   /* JSON path of the value being read */
  gsize   plen;
  GError *error;       /* "PATH: message", no position yet; owned */
} PlJsonReader;

/* Extends the path by ".field" (nothing when NULL) or "[index]"; returns the
 * length to give back to _pl_json_pop(). */
gsize       _pl_json_push       (PlJsonReader *r, const char *field);
gsize       _pl_json_push_index (PlJsonReader *r, guint index);
void        _pl_json_pop        (PlJsonReader *r, gsize old);

/* Records the first error at the current path extended by `field`. Returns FALSE. */
gboolean    _pl_json_fail       (PlJsonReader *r, PlSceneError code, const char *field,
                                 const char *format, ...) G_GNUC_PRINTF (4, 5);
gboolean    _pl_json_missing    (PlJsonReader *r, const char *field);

/* "a string", "an array", ... for messages. */
const char *_pl_json_type_name  (const cJSON *v);

/* Maps the members of `obj` onto slot[i] by names[i] (NULL when absent).
 * A member not in names[] or given twice is an error. */
gboolean    _pl_json_fields     (PlJsonReader *r, const cJSON *obj, const char *const *names, guint n,
                                 const cJSON **slot);

/* Getters: a missing optional field takes `def`. */
gboolean    _pl_json_number     (PlJsonReader *r, const cJSON *v, const char *field, gboolean required,
                                 double def, double *out);
/* An integer in [0, 2^32); always required. */
gboolean    _pl_json_index      (PlJsonReader *r, const cJSON *v, const char *field, guint *out);
/* Valid UTF-8; *out is newly allocated. */
gboolean    _pl_json_string     (PlJsonReader *r, const cJSON *v, const char *field, const char *def, char **out);
gboolean    _pl_json_bool       (PlJsonReader *r, const cJSON *v, const char *field, gboolean def, gboolean *out);
/* A string among names[0..n); `what` names the enumeration; def < 0: required. */
gboolean    _pl_json_enum       (PlJsonReader *r, const cJSON *v, const char *field, const char *const *names,
                                 guint n, const char *what, int def, int *out);
/* [x, y] and [x, y, z]; def NULL: required. */
gboolean    _pl_json_vec2       (PlJsonReader *r, const cJSON *v, const char *field, PlVec2 *out);
gboolean    _pl_json_vec3       (PlJsonReader *r, const cJSON *v, const char *field, const double *def, PlVec3 *out);

/* Calls read(r, element, data) for each element of an array, with the path
 * extended to "field[i]"; stops at the first failure. */
typedef gboolean (*PlJsonReadFunc) (PlJsonReader *r, const cJSON *v, gpointer data);
gboolean    _pl_json_array      (PlJsonReader *r, const cJSON *v, const char *field, gboolean required,
                                 PlJsonReadFunc read, gpointer data);

/* Checks that root is an object whose "format" is `format` and "version" is 1. */
gboolean    _pl_json_header     (PlJsonReader *r, const cJSON *root, const char *format);

G_END_DECLS
