/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-scene-io.h: the scene file format (docs/scene-format.md), read and written with cJSON.
 *
 * Loading is all or nothing: on any error NULL is returned and the error
 * message reads "FILE:LINE:COLUMN: JSON.PATH: what is wrong". Saving writes a
 * temporary file beside the target and renames it over the target, so a
 * crash never leaves a half-written scene. load → save → load gives an
 * identical scene, and saving it again gives identical bytes. */
#pragma once

#include "pl-scene.h"

G_BEGIN_DECLS

/* Parses `len` bytes of JSON; `display_name` names the source in messages. */
PlScene *pl_scene_load_from_data (const char *data, gsize len, const char *display_name,
                                  PlCatalog *catalog, GError **error);
PlScene *pl_scene_load           (const char *path, PlCatalog *catalog, GError **error);
/* The canonical serialization, NUL-terminated, owned by the caller. */
char    *pl_scene_to_data        (const PlScene *scene, gsize *len);
gboolean pl_scene_save           (const PlScene *scene, const char *path, GError **error);

/* Walkthrough path files ("format": "portolan-path"). */
PlPath  *pl_path_load_from_data  (const char *data, gsize len, const char *display_name, GError **error);
PlPath  *pl_path_load            (const char *path, GError **error);
char    *pl_path_to_data         (const PlPath *path, gsize *len);
gboolean pl_path_save            (const PlPath *path, const char *filename, GError **error);

/* Writes `len` bytes to `path` atomically (temporary file + rename). */
gboolean pl_file_write_atomic    (const char *path, const char *data, gsize len, GError **error);

G_END_DECLS
