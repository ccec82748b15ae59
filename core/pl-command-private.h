/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-command-private.h: the command struct, shared by pl-command.c (the
 * commands) and pl-undo-stack.c (the stack, which merges pose commands). */
#pragma once

#include "pl-command.h"

G_BEGIN_DECLS

typedef enum {
  PL_OP_POSES,
  PL_OP_ADD,
  PL_OP_DELETE,
  PL_OP_DOOR,
  PL_OP_TOPOLOGY,
  PL_OP_GROUP,
} PlCommandOp;

/* The primary fields of an object: everything derived is recomputed. */
typedef struct {
  guint  type, storey;
  PlVec3 position;
  double yaw;
  PlVec3 scale;
} PlObjectPrimary;

typedef struct {
  PL_ARRAY (PlWall)    walls;
  PL_ARRAY (PlOpening) openings;
  PL_ARRAY (PlPortal)  portals;
} PlTopology;

struct _PlCommand {
  PlCommandOp     op;
  PlCommandKind kind;
  guint         merge_key;
  gint          subject;
  gint          subject_type;
  union {
    struct { PlPoseArray before, after; } poses;
    struct { PlObjectPrimary prim; guint index; } object;   /* ADD: index once done */
    struct { guint opening; gboolean open; } door;
    struct { PlTopology before, after; } topo;
    struct { PlCommand **children; guint n; } group;
  } u;
};

G_END_DECLS
