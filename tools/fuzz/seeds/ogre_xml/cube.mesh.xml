<?xml version="1.0"?>
<mesh xmlns:mp="urn:meshpress:ogre-xml:1" mp:version="[MeshSerializer_v1.100]" mp:endian="little">
	<submeshes>
		<submesh material="BaseWhite" usesharedvertices="false" use32bitindexes="false" operationtype="triangle_list">
			<faces count="12">
				<face v1="0" v2="1" v3="2" />
				<face v1="2" v2="3" v3="0" />
				<face v1="4" v2="5" v3="6" />
				<face v1="6" v2="7" v3="4" />
				<face v1="8" v2="9" v3="10" />
				<face v1="10" v2="11" v3="8" />
				<face v1="12" v2="13" v3="14" />
				<face v1="14" v2="15" v3="12" />
				<face v1="16" v2="17" v3="18" />
				<face v1="18" v2="19" v3="16" />
				<face v1="20" v2="21" v3="22" />
				<face v1="22" v2="23" v3="20" />
			</faces>
			<geometry vertexcount="24">
				<mp:declaration>
					<mp:element source="0" type="2" semantic="1" offset="0" index="0" typename="FLOAT3" />
					<mp:element source="0" type="2" semantic="4" offset="12" index="0" typename="FLOAT3" />
					<mp:element source="0" type="1" semantic="7" offset="24" index="0" typename="FLOAT2" />
				</mp:declaration>
				<vertexbuffer positions="true" normals="true" texture_coord_dimensions_0="float2" texture_coords="1" mp:source="0" mp:stride="32">
					<vertex>
						<position x="-50" y="-50" z="50" />
						<normal x="0" y="-1" z="0" />
						<texcoord u="1" v="1" />
					</vertex>
					<vertex>
						<position x="-50" y="-50" z="-50" />
						<normal x="0" y="-1" z="0" />
						<texcoord u="1" v="0" />
					</vertex>
					<vertex>
						<position x="50" y="-50" z="-50" />
						<normal x="0" y="-1" z="0" />
						<texcoord u="0" v="0" />
					</vertex>
					<vertex>
						<position x="50" y="-50" z="50" />
						<normal x="0" y="-1" z="0" />
						<texcoord u="0" v="1" />
					</vertex>
					<vertex>
						<position x="-50" y="50" z="50" />
						<normal x="0" y="1" z="0" />
						<texcoord u="0" v="1" />
					</vertex>
					<vertex>
						<position x="50" y="50" z="50" />
						<normal x="0" y="1" z="0" />
						<texcoord u="1" v="1" />
					</vertex>
					<vertex>
						<position x="50" y="50" z="-50" />
						<normal x="0" y="1" z="0" />
						<texcoord u="1" v="0" />
					</vertex>
					<vertex>
						<position x="-50" y="50" z="-50" />
						<normal x="0" y="1" z="0" />
						<texcoord u="0" v="0" />
					</vertex>
					<vertex>
						<position x="-50" y="-50" z="50" />
						<normal x="0" y="0" z="1" />
						<texcoord u="0" v="1" />
					</vertex>
					<vertex>
						<position x="50" y="-50" z="50" />
						<normal x="0" y="0" z="1" />
						<texcoord u="1" v="1" />
					</vertex>
					<vertex>
						<position x="50" y="50" z="50" />
						<normal x="0" y="0" z="1" />
						<texcoord u="1" v="0" />
					</vertex>
					<vertex>
						<position x="-50" y="50" z="50" />
						<normal x="0" y="0" z="1" />
						<texcoord u="0" v="0" />
					</vertex>
					<vertex>
						<position x="50" y="-50" z="50" />
						<normal x="1" y="0" z="0" />
						<texcoord u="0" v="1" />
					</vertex>
					<vertex>
						<position x="50" y="-50" z="-50" />
						<normal x="1" y="0" z="0" />
						<texcoord u="1" v="1" />
					</vertex>
					<vertex>
						<position x="50" y="50" z="-50" />
						<normal x="1" y="0" z="0" />
						<texcoord u="1" v="0" />
					</vertex>
					<vertex>
						<position x="50" y="50" z="50" />
						<normal x="1" y="0" z="0" />
						<texcoord u="0" v="0" />
					</vertex>
					<vertex>
						<position x="50" y="-50" z="-50" />
						<normal x="0" y="0" z="-1" />
						<texcoord u="0" v="1" />
					</vertex>
					<vertex>
						<position x="-50" y="-50" z="-50" />
						<normal x="0" y="0" z="-1" />
						<texcoord u="1" v="1" />
					</vertex>
					<vertex>
						<position x="-50" y="50" z="-50" />
						<normal x="0" y="0" z="-1" />
						<texcoord u="1" v="0" />
					</vertex>
					<vertex>
						<position x="50" y="50" z="-50" />
						<normal x="0" y="0" z="-1" />
						<texcoord u="0" v="0" />
					</vertex>
					<vertex>
						<position x="-50" y="-50" z="-50" />
						<normal x="-1" y="0" z="0" />
						<texcoord u="0" v="1" />
					</vertex>
					<vertex>
						<position x="-50" y="-50" z="50" />
						<normal x="-1" y="0" z="0" />
						<texcoord u="1" v="1" />
					</vertex>
					<vertex>
						<position x="-50" y="50" z="50" />
						<normal x="-1" y="0" z="0" />
						<texcoord u="1" v="0" />
					</vertex>
					<vertex>
						<position x="-50" y="50" z="-50" />
						<normal x="-1" y="0" z="0" />
						<texcoord u="0" v="0" />
					</vertex>
				</vertexbuffer>
			</geometry>
		</submesh>
	</submeshes>
	<submeshnames>
		<submeshname name="submesh0" index="0" />
	</submeshnames>
	<mp:bounds minx="-50" miny="-50" minz="-50" maxx="50" maxy="50" maxz="50" radius="86.60254" />
	<mp:edgelists>
		<mp:edgelist lodindex="0" manual="false" closed="true">
			<mp:triangles count="12">
0 0 0 1 2 0 1 2 0 -10000 0 -5e+05
0 0 2 3 0 2 3 0 0 -10000 0 -5e+05
0 0 4 5 6 4 5 6 -0 10000 0 -5e+05
0 0 6 7 4 6 7 4 0 10000 0 -5e+05
0 0 8 9 10 0 3 5 0 0 10000 -5e+05
0 0 10 11 8 5 4 0 0 0 10000 -5e+05
0 0 12 13 14 3 2 6 10000 0 0 -5e+05
0 0 14 15 12 6 5 3 10000 0 -0 -5e+05
0 0 16 17 18 2 1 7 0 0 -10000 -5e+05
0 0 18 19 16 7 6 2 0 0 -10000 -5e+05
0 0 20 21 22 1 0 4 -10000 0 0 -5e+05
0 0 22 23 20 4 7 1 -10000 0 -0 -5e+05</mp:triangles>
			<mp:edgegroup vertexset="0" tristart="0" tricount="12" count="18">
0 10 0 1 0 1 0
0 8 1 2 1 2 0
0 1 2 0 2 0 0
1 6 2 3 2 3 0
1 4 3 0 3 0 0
2 5 4 5 4 5 0
2 7 5 6 5 6 0
2 3 6 4 6 4 0
3 9 6 7 6 7 0
3 11 7 4 7 4 0
4 7 9 10 3 5 0
4 5 10 8 5 0 0
5 10 11 8 4 0 0
6 9 13 14 2 6 0
6 7 14 12 6 3 0
8 11 17 18 1 7 0
8 9 18 16 7 2 0
10 11 22 20 4 1 0</mp:edgegroup>
		</mp:edgelist>
	</mp:edgelists>
</mesh>
