<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<schemalist gettext-domain="portolan">
  <schema id="org.portolan.Portolan" path="/org/portolan/Portolan/">
    <key name="method" type="s">
      <choices>
        <choice value="none"/>
        <choice value="vfc-box"/>
        <choice value="vfc-circle"/>
        <choice value="pvs+vfc"/>
        <choice value="dv-object"/>
        <choice value="dv-polygon"/>
      </choices>
      <default>'dv-object'</default>
      <summary>Culling method</summary>
      <description>How the 3D view decides which cells, objects and polygons to draw.</description>
    </key>
    <key name="lighting" type="s">
      <choices>
        <choice value="shader"/>
        <choice value="software"/>
      </choices>
      <default>'shader'</default>
      <summary>Lighting path</summary>
      <description>Shader lighting on the graphics card, or software vertex colours computed on the processor.</description>
    </key>
    <!-- How the windows are drawn: "gl" by GTK's OpenGL renderer; "software"
         by its cairo renderer, which redraws only what changed; "automatic"
         cairo when OpenGL is a software rasterizer (Mesa llvmpipe), else
         OpenGL. Read at start-up; GSK_RENDERER in the environment overrides
         it; the 3D view renders with OpenGL either way (ui/pl-window-drawing.c). -->
    <key name="window-drawing" type="s">
      <choices>
        <choice value="automatic"/>
        <choice value="gl"/>
        <choice value="software"/>
      </choices>
      <default>"automatic"</default>
      <summary>Window drawing</summary>
      <description>How the windows are drawn: with OpenGL, with software that redraws only what changed, or automatically (software when OpenGL itself runs on the processor). Read at start-up.</description>
    </key>
    <key name="illumination-textures" type="b">
      <default>true</default>
      <summary>Illumination textures</summary>
      <description>Soft shadow maps on walls and the floor reflection of lights.</description>
    </key>
    <key name="side-panel-visible" type="b">
      <default>true</default>
      <summary>Show the side panel</summary>
      <description>Statistics, teaching mode, the editing tools and the furniture catalog beside the views.</description>
    </key>
    <key name="side-panel-width" type="i">
      <range min="0" max="4000"/>
      <default>340</default>
      <summary>Width of the side panel</summary>
      <description>In pixels.</description>
    </key>
    <key name="side-page" type="s">
      <choices>
        <choice value="statistics"/>
        <choice value="teaching"/>
        <choice value="editing"/>
      </choices>
      <default>'statistics'</default>
      <summary>Page of the side panel</summary>
      <description>What the side panel shows: the statistics, teaching mode or the editing tools and furniture catalog.</description>
    </key>
    <key name="plan-position" type="i">
      <range min="0" max="8000"/>
      <default>700</default>
      <summary>Width of the plan view</summary>
      <description>Position of the divider between the plan view and the 3D view, in pixels.</description>
    </key>
    <key name="last-file" type="s">
      <default>''</default>
      <summary>Last scene</summary>
      <description>The scene file opened or saved last.</description>
    </key>
    <key name="window-width" type="i">
      <range min="320" max="16000"/>
      <default>1600</default>
      <summary>Window width</summary>
      <description>Width of the main window, in pixels.</description>
    </key>
    <key name="window-height" type="i">
      <range min="240" max="16000"/>
      <default>900</default>
      <summary>Window height</summary>
      <description>Height of the main window, in pixels.</description>
    </key>
    <key name="window-maximized" type="b">
      <default>false</default>
      <summary>Window maximized</summary>
      <description>Whether the main window is maximized.</description>
    </key>
    <key name="autosave-interval" type="u">
      <range min="0" max="3600"/>
      <default>30</default>
      <summary>Autosave interval</summary>
      <description>Seconds after an edit until unsaved changes are written to the recovery file; 0 turns autosave off.</description>
    </key>
  </schema>
</schemalist>
