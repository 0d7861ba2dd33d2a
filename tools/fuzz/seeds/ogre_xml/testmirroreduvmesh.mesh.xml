<?xml version="1.0"?>
<mesh xmlns:mp="urn:meshpress:ogre-xml:1" mp:version="[MeshSerializer_v1.100]" mp:endian="little">
	<sharedgeometry vertexcount="8">
		<mp:declaration>
			<mp:element source="0" type="2" semantic="1" offset="0" index="0" typename="FLOAT3" />
			<mp:element source="0" type="2" semantic="4" offset="12" index="0" typename="FLOAT3" />
			<mp:element source="0" type="1" semantic="7" offset="24" index="0" typename="FLOAT2" />
			<mp:element source="0" type="3" semantic="9" offset="32" index="0" typename="FLOAT4" />
		</mp:declaration>
		<vertexbuffer positions="true" normals="true" texture_coord_dimensions_0="float2" tangents="true" tangent_dimensions="4" texture_coords="1" mp:source="0" mp:stride="48">
			<vertex>
				<position x="10.003514" y="0" z="10.003514" />
				<normal x="0" y="1" z="0" />
				<texcoord u="1.0000002" v="1.0000001" />
				<tangent x="-1" y="0" z="-1.1920928e-07" w="-1" />
			</vertex>
			<vertex>
				<position x="30.010546" y="0" z="10.003514" />
				<normal x="0" y="1" z="0" />
				<texcoord u="1.1920929e-07" v="1" />
				<tangent x="-1" y="0" z="-1.4305114e-07" w="-1" />
			</vertex>
			<vertex>
				<position x="10.003514" y="0" z="-10.003514" />
				<normal x="0" y="1" z="0" />
				<texcoord u="1.0000001" v="5.9604645e-08" />
				<tangent x="-1" y="0" z="-1.5497206e-07" w="-1" />
			</vertex>
			<vertex>
				<position x="30.010546" y="0" z="-10.003514" />
				<normal x="0" y="1" z="0" />
				<texcoord u="3.5762787e-07" v="-1.1920929e-07" />
				<tangent x="-1" y="0" z="-1.788139e-07" w="-1" />
			</vertex>
			<vertex>
				<position x="-10.003514" y="0" z="10.003514" />
				<normal x="0" y="1" z="0" />
				<texcoord u="1.1920929e-07" v="1.0000001" />
				<tangent x="1" y="0" z="1.1920929e-07" w="1" />
			</vertex>
			<vertex>
				<position x="10.003514" y="0" z="10.003514" />
				<normal x="0" y="1" z="0" />
				<texcoord u="1.0000002" v="1" />
				<tangent x="1" y="0" z="1.4305115e-07" w="1" />
			</vertex>
			<vertex>
				<position x="-10.003514" y="0" z="-10.003514" />
				<normal x="0" y="1" z="0" />
				<texcoord u="2.3841858e-07" v="5.9604645e-08" />
				<tangent x="1" y="0" z="1.5497207e-07" w="1" />
			</vertex>
			<vertex>
				<position x="10.003514" y="0" z="-10.003514" />
				<normal x="0" y="1" z="0" />
				<texcoord u="1" v="-1.1920929e-07" />
				<tangent x="1" y="0" z="1.7881393e-07" w="1" />
			</vertex>
		</vertexbuffer>
	</sharedgeometry>
	<submeshes>
		<submesh material="QuadSh" usesharedvertices="true" use32bitindexes="true" operationtype="triangle_list">
			<faces count="4">
				<face v1="0" v2="1" v3="2" />
				<face v1="2" v2="1" v3="3" />
				<face v1="4" v2="5" v3="6" />
				<face v1="6" v2="5" v3="7" />
			</faces>
		</submesh>
	</submeshes>
	<mp:bounds minx="-10.003514" miny="2.582584e-12" minz="-10.003514" maxx="30.010546" maxy="2.587033e-12" maxz="10.003514" radius="31.633892" />
	<mp:edgelists>
		<mp:edgelist lodindex="0" manual="false" closed="false">
			<mp:triangles count="4">
0 0 0 1 2 0 1 2 -0 400.28125 0 -0
0 0 2 1 3 2 1 3 0 400.28125 0 -0
0 0 4 5 6 4 0 5 -0 400.2812 0 -0
0 0 6 5 7 5 0 2 0 400.2812 0 -0</mp:triangles>
			<mp:edgegroup vertexset="0" tristart="0" tricount="4" count="9">
0 4294967295 0 1 0 1 1
0 1 1 2 1 2 0
0 3 2 0 2 0 0
1 4294967295 1 3 1 3 1
1 4294967295 3 2 3 2 1
2 4294967295 4 5 4 0 1
2 3 5 6 0 5 0
2 4294967295 6 4 5 4 1
3 4294967295 7 6 2 5 1</mp:edgegroup>
		</mp:edgelist>
	</mp:edgelists>
</mesh>
