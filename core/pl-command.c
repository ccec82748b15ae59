/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-command"
#include "config.h"

#include <string.h>

#include "pl-command-private.h"
#include "pl-catalog.h"

G_DEFINE_QUARK (pl-command-error-quark, pl_command_error)

/* ---- PlChanges ---- */

void
pl_changes_clear (PlChanges *c)
{
  PL_ARRAY_CLEAR (c->objects);
  PL_ARRAY_CLEAR (c->openings);
  c->flags = 0;
}

void
pl_changes_reset (PlChanges *c)
{
  c->objects.n = 0;
  c->openings.n = 0;
  c->flags = 0;
}

/* Inserts keeping the list sorted and free of duplicates. */
static void
list_insert (guint **v, guint *n, guint *cap, guint value)
{
  guint k = 0;
  while (k < *n && (*v)[k] < value)
    k++;
  if (k < *n && (*v)[k] == value)
    return;
  *v = pl_array_reserve (*v, cap, *n + 1, sizeof (guint));
  memmove (&(*v)[k + 1], &(*v)[k], (*n - k) * sizeof (guint));
  (*v)[k] = value;
  (*n)++;
}

static void
changes_add_object (PlChanges *c, guint object)
{
  if (c == NULL)
    return;
  c->flags |= PL_CHANGE_OBJECTS;
  list_insert (&c->objects.v, &c->objects.n, &c->objects.cap, object);
}

static void
changes_add_opening (PlChanges *c, guint opening)
{
  if (c == NULL)
    return;
  c->flags |= PL_CHANGE_DOORS;
  list_insert (&c->openings.v, &c->openings.n, &c->openings.cap, opening);
}

static void
changes_add_flags (PlChanges *c, PlChangeFlags flags)
{
  if (c != NULL)
    c->flags |= flags;
}

static void
changes_merge (PlChanges *dst, const PlChanges *src)
{
  if (dst == NULL)
    return;
  dst->flags |= src->flags;
  for (guint i = 0; i < src->objects.n; i++)
    list_insert (&dst->objects.v, &dst->objects.n, &dst->objects.cap, src->objects.v[i]);
  for (guint i = 0; i < src->openings.n; i++)
    list_insert (&dst->openings.v, &dst->openings.n, &dst->openings.cap, src->openings.v[i]);
}

/* ---- constructors ---- */

static PlCommand *
command_new (PlCommandOp op, PlCommandKind kind)
{
  PlCommand *c = g_new0 (PlCommand, 1);
  c->op = op;
  c->kind = kind;
  c->subject = -1;
  c->subject_type = -1;
  return c;
}

static gboolean
check_object (const PlScene *scene, guint object, GError **error)
{
  if (object < scene->objects.n)
    return TRUE;
  g_set_error (error, PL_COMMAND_ERROR, PL_COMMAND_ERROR_INDEX,
               "objects[%u]: no such object (the scene has %u)", object, scene->objects.n);
  return FALSE;
}

PlCommand *
pl_command_new_set_poses (const PlScene *scene, PlCommandKind kind,
                          const PlObjectPose *poses, guint n, GError **error)
{
  gboolean changes = FALSE;
  for (guint i = 0; i < n; i++)
    {
      if (!check_object (scene, poses[i].object, error))
        return NULL;
      for (guint j = 0; j < i; j++)
        if (poses[j].object == poses[i].object)
          {
            g_set_error (error, PL_COMMAND_ERROR, PL_COMMAND_ERROR_INDEX,
                         "objects[%u]: listed twice in one pose command", poses[i].object);
            return NULL;
          }
      const PlObject *o = &scene->objects.v[poses[i].object];
      /* Exact comparison on purpose: any different double is a real change. */
      if (o->position.x != poses[i].position.x || o->position.y != poses[i].position.y ||
          o->position.z != poses[i].position.z || o->yaw != poses[i].yaw)
        changes = TRUE;
    }
  if (!changes)
    {
      g_set_error_literal (error, PL_COMMAND_ERROR, PL_COMMAND_ERROR_NO_CHANGE,
                           "every object is already in place");
      return NULL;
    }
  PlCommand *c = command_new (PL_OP_POSES, kind);
  for (guint i = 0; i < n; i++)
    {
      const PlObject *o = &scene->objects.v[poses[i].object];
      PlObjectPose before = { poses[i].object, o->position, o->yaw };
      PL_ARRAY_APPEND (c->u.poses.before, before);
      PL_ARRAY_APPEND (c->u.poses.after, poses[i]);
    }
  c->subject = (gint) poses[0].object;
  c->subject_type = (gint) scene->objects.v[poses[0].object].type;
  return c;
}

PlCommand *
pl_command_new_add_object (const PlScene *scene, guint type, guint storey,
                           PlVec3 position, double yaw, PlVec3 scale, GError **error)
{
  if (type >= pl_catalog_n_types (scene->catalog) || storey >= scene->storeys.n)
    {
      g_set_error (error, PL_COMMAND_ERROR, PL_COMMAND_ERROR_INDEX,
                   "no furniture type %u or storey %u", type, storey);
      return NULL;
    }
  PlCommand *c = command_new (PL_OP_ADD, PL_COMMAND_ADD);
  c->u.object.prim = (PlObjectPrimary) { type, storey, position, yaw, scale };
  c->subject_type = (gint) type;
  return c;
}

PlCommand *
pl_command_new_delete_object (const PlScene *scene, guint object, GError **error)
{
  if (!check_object (scene, object, error))
    return NULL;
  const PlObject *o = &scene->objects.v[object];
  PlCommand *c = command_new (PL_OP_DELETE, PL_COMMAND_DELETE);
  c->u.object.prim = (PlObjectPrimary) { o->type, o->storey, o->position, o->yaw, o->scale };
  c->u.object.index = object;
  c->subject = (gint) object;
  c->subject_type = (gint) o->type;
  return c;
}

PlCommand *
pl_command_new_set_door (const PlScene *scene, guint opening, gboolean open, GError **error)
{
  if (opening >= scene->openings.n)
    {
      g_set_error (error, PL_COMMAND_ERROR, PL_COMMAND_ERROR_INDEX,
                   "openings[%u]: no such opening (the scene has %u)", opening, scene->openings.n);
      return NULL;
    }
  const PlOpening *op = &scene->openings.v[opening];
  if (op->kind != PL_OPENING_DOOR)
    {
      g_set_error (error, PL_COMMAND_ERROR, PL_COMMAND_ERROR_KIND,
                   "openings[%u]: a window has no door to open or close", opening);
      return NULL;
    }
  if (op->open == !!open)
    {
      g_set_error (error, PL_COMMAND_ERROR, PL_COMMAND_ERROR_NO_CHANGE,
                   "openings[%u]: the door is already %s", opening, open ? "open" : "closed");
      return NULL;
    }
  PlCommand *c = command_new (PL_OP_DOOR, PL_COMMAND_DOOR);
  c->u.door.opening = opening;
  c->u.door.open = !!open;
  c->subject = (gint) opening;
  return c;
}

#define COPY_INTO(dst, src, count) G_STMT_START { \
    for (guint i_ = 0; i_ < (count); i_++) PL_ARRAY_APPEND ((dst), (src)[i_]); \
  } G_STMT_END

PlCommand *
pl_command_new_topology (const PlScene *scene, PlCommandKind kind,
                         const PlWall *walls, guint n_walls,
                         const PlOpening *openings, guint n_openings,
                         const PlPortal *portals, guint n_portals)
{
  PlCommand *c = command_new (PL_OP_TOPOLOGY, kind);
  PlTopology *b = &c->u.topo.before, *a = &c->u.topo.after;
  COPY_INTO (b->walls, scene->walls.v, scene->walls.n);
  COPY_INTO (b->openings, scene->openings.v, scene->openings.n);
  COPY_INTO (b->portals, scene->portals.v, scene->portals.n);
  COPY_INTO (a->walls, walls, n_walls);
  COPY_INTO (a->openings, openings, n_openings);
  COPY_INTO (a->portals, portals, n_portals);
  /* A cut adds its opening last: that is the subject. */
  if (n_openings > scene->openings.n)
    c->subject = (gint) n_openings - 1;
  return c;
}

PlCommand *
pl_command_new_group (PlCommandKind kind, PlCommand **children, guint n)
{
  PlCommand *c = command_new (PL_OP_GROUP, kind);
  c->u.group.children = g_memdup2 (children, n * sizeof (PlCommand *));
  c->u.group.n = n;
  /* The subject is the child that gives the group its kind (a delete whose
   * dependents fall first is still about the deleted piece). */
  for (guint i = 0; i < n; i++)
    if (children[i]->kind == kind || i == n - 1)
      {
        c->subject = children[i]->subject;
        c->subject_type = children[i]->subject_type;
        break;
      }
  return c;
}

static void
topology_clear (PlTopology *t)
{
  PL_ARRAY_CLEAR (t->walls);
  PL_ARRAY_CLEAR (t->openings);
  PL_ARRAY_CLEAR (t->portals);
}

void
pl_command_free (PlCommand *c)
{
  if (c == NULL)
    return;
  switch (c->op)
    {
    case PL_OP_POSES:
      PL_ARRAY_CLEAR (c->u.poses.before);
      PL_ARRAY_CLEAR (c->u.poses.after);
      break;
    case PL_OP_TOPOLOGY:
      topology_clear (&c->u.topo.before);
      topology_clear (&c->u.topo.after);
      break;
    case PL_OP_GROUP:
      for (guint i = 0; i < c->u.group.n; i++)
        pl_command_free (c->u.group.children[i]);
      g_free (c->u.group.children);
      break;
    case PL_OP_ADD:
    case PL_OP_DELETE:
    case PL_OP_DOOR:
      break;
    }
  g_free (c);
}

PlCommandKind pl_command_get_kind (const PlCommand *c) { return c->kind; }
gint pl_command_get_subject (const PlCommand *c) { return c->subject; }
gint pl_command_get_subject_type (const PlCommand *c) { return c->subject_type; }
void pl_command_set_merge_key (PlCommand *c, guint key) { c->merge_key = key; }

/* ---- execution ---- */

static void
apply_poses (PlScene *scene, const PlPoseArray *poses, PlChanges *changes)
{
  for (guint i = 0; i < poses->n; i++)
    {
      const PlObjectPose *p = &poses->v[i];
      PlObject *o = &scene->objects.v[p->object];
      o->position = p->position;
      o->yaw = p->yaw;
      pl_scene_update_object (scene, p->object);
      changes_add_object (changes, p->object);
    }
}

/* The inverse of pl_scene_remove_object(): puts an object back at `index`,
 * shifting the ones above it up and renumbering the cell lists, so the scene
 * is exactly what it was before the removal. */
static void
scene_insert_object (PlScene *scene, guint index, const PlObjectPrimary *prim)
{
  PL_ARRAY_PUSH (scene->objects);
  memmove (&scene->objects.v[index + 1], &scene->objects.v[index],
           (scene->objects.n - 1 - index) * sizeof (PlObject));
  /* The slot still holds a copy of the object that moved up (its cell list
   * pointer belongs to that one now): start from zero. */
  PlObject *o = &scene->objects.v[index];
  memset (o, 0, sizeof *o);
  o->type = prim->type;
  o->storey = prim->storey;
  o->position = prim->position;
  o->yaw = prim->yaw;
  o->scale = prim->scale;
  for (guint i = 0; i < scene->cells.n; i++)
    {
      PlCell *c = &scene->cells.v[i];
      for (guint k = 0; k < c->objects.n; k++)
        if (c->objects.v[k] >= index)
          c->objects.v[k]++;
    }
  pl_scene_update_object (scene, index);
}

static void
topology_apply (PlScene *scene, const PlTopology *t)
{
  scene->walls.n = 0;
  scene->openings.n = 0;
  scene->portals.n = 0;
  COPY_INTO (scene->walls, t->walls.v, t->walls.n);
  COPY_INTO (scene->openings, t->openings.v, t->openings.n);
  COPY_INTO (scene->portals, t->portals.v, t->portals.n);
  pl_scene_finish (scene);
  scene->revision++;
}

static void
command_run (PlCommand *c, PlScene *scene, gboolean undo, PlChanges *changes)
{
  switch (c->op)
    {
    case PL_OP_POSES:
      apply_poses (scene, undo ? &c->u.poses.before : &c->u.poses.after, changes);
      break;
    case PL_OP_ADD:
      if (undo)
        pl_scene_remove_object (scene, c->u.object.index);
      else
        {
          const PlObjectPrimary *p = &c->u.object.prim;
          c->u.object.index = pl_scene_add_object (scene, p->type, p->storey, p->position, p->yaw, p->scale);
          pl_scene_update_object (scene, c->u.object.index);
          c->subject = (gint) c->u.object.index;
        }
      changes_add_flags (changes, PL_CHANGE_STRUCTURE);
      break;
    case PL_OP_DELETE:
      if (undo)
        scene_insert_object (scene, c->u.object.index, &c->u.object.prim);
      else
        pl_scene_remove_object (scene, c->u.object.index);
      changes_add_flags (changes, PL_CHANGE_STRUCTURE);
      break;
    case PL_OP_DOOR:
      pl_scene_set_door_open (scene, c->u.door.opening, undo ? !c->u.door.open : c->u.door.open);
      changes_add_opening (changes, c->u.door.opening);
      break;
    case PL_OP_TOPOLOGY:
      topology_apply (scene, undo ? &c->u.topo.before : &c->u.topo.after);
      changes_add_flags (changes, PL_CHANGE_TOPOLOGY);
      break;
    case PL_OP_GROUP:
      {
        PlChanges part = { 0 };
        for (guint i = 0; i < c->u.group.n; i++)
          {
            guint k = undo ? c->u.group.n - 1 - i : i;
            pl_changes_reset (&part);
            command_run (c->u.group.children[k], scene, undo, &part);
            changes_merge (changes, &part);
          }
        pl_changes_clear (&part);
        if (!undo)
          for (guint i = 0; i < c->u.group.n; i++)
            if (c->u.group.children[i]->kind == c->kind)
              {
                c->subject = c->u.group.children[i]->subject;
                break;
              }
      }
      break;
    }
}

void
pl_command_do (PlCommand *c, PlScene *scene, PlChanges *changes)
{
  if (changes)
    pl_changes_reset (changes);
  command_run (c, scene, FALSE, changes);
}

void
pl_command_undo (PlCommand *c, PlScene *scene, PlChanges *changes)
{
  if (changes)
    pl_changes_reset (changes);
  command_run (c, scene, TRUE, changes);
}
