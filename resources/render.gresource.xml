<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<gresources>
  <gresource prefix="/org/portolan/render">
    <file>shaders/scene-hw.vert.glsl</file>
    <file>shaders/scene-sw.vert.glsl</file>
    <file>shaders/scene.frag.glsl</file>
    <file>shaders/reflect.vert.glsl</file>
    <file>shaders/reflect.frag.glsl</file>
    <file>shaders/id.vert.glsl</file>
    <file>shaders/id.frag.glsl</file>
  </gresource>
</gresources>
