<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand the way exporters do: CRLF, comments, attributes in any order -->
<mesh>
  <submeshes>
    <submesh material="Wall" >
      <faces>
        <face v3="2" v1="0" v2="1"/>
        <!-- a comment between faces -->
        <face v1="0" v2="2" v3="3"/>
      </faces>
      <geometry vertexcount="4">
        <vertexbuffer colours_diffuse="true" positions="true" normals="yes" texture_coords="1">
          <vertex><position x="0" y="0" z="0"/><normal x="0" y="0" z="1"/>
            <colour_diffuse value="1 0 0"/><texcoord u="0" v="0"/></vertex>
          <vertex><position x="1" y="0" z="0"/><normal x="0" y="0" z="1"/>
            <colour_diffuse value="0 1 0 0.5"/><texcoord v="0" u="1"/></vertex>
          <vertex><position x="1" y="1" z="0"/><normal x="0" y="0" z="1"/>
            <colour_diffuse value="0.0117647 0.2 0.4 1"/><texcoord u="1" v="1"/></vertex>
          <vertex><position z="0" y="1" x="0"/><normal x="0" y="0" z="1"/>
            <colour_diffuse value="1 1 1 1"/><texcoord u="0" v="1"/></vertex>
        </vertexbuffer>
      </geometry>
    </submesh>
    <submesh material="Strip" usesharedvertices="true" operationtype="triangle_strip">
      <faces count="2"><face v1="0" v2="1" v3="2"/><face v1="3"/></faces>
    </submesh>
  </submeshes>
  <sharedgeometry vertexcount="4">
    <vertexbuffer positions="true">
      <vertex><position x="0" y="0" z="1"/></vertex>
      <vertex><position x="1" y="0" z="1"/></vertex>
      <vertex><position x="0" y="1" z="1"/></vertex>
      <vertex><position x="1" y="1" z="1"/></vertex>
    </vertexbuffer>
  </sharedgeometry>
</mesh>
