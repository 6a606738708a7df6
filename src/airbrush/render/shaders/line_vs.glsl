// The CPU line method: six vertices (two triangles) per extracted edge, with no vertex attributes: vertex
// i draws corner i % 6 of edge u_first + i / 6, whose endpoints are texels 2e and 2e + 1 of u_endpoints.
// (One plain draw per kind rather than one instance per edge: Mesa's software rasterizers pay per instance.)
uniform samplerBuffer u_endpoints;
uniform int u_first;
uniform int u_kind;
uniform float u_width[6];
out float v_across;
out vec4 v_center;
flat out int v_kind;
const vec2 kCorners[6] = vec2[6](vec2(0, -1), vec2(0, 1), vec2(1, -1), vec2(1, -1), vec2(0, 1), vec2(1, 1));
void main() {
  int edge = u_first + gl_VertexID / 6;
  vec2 corner = kCorners[gl_VertexID % 6];
  vec3 p0 = texelFetch(u_endpoints, 2 * edge).xyz, p1 = texelFetch(u_endpoints, 2 * edge + 1).xyz;
  gl_Position = line_corner(u_mvp * vec4(p0, 1.0), u_mvp * vec4(p1, 1.0), corner.x, corner.y, u_width[u_kind],
                            v_across, v_center);
  v_kind = u_kind;
}
