// The CPU line method: six vertices (two triangles) per segment, with no vertex attributes: vertex i draws
// corner i % 6 of segment s = u_first + i / 6, whose clip-space endpoints are texels 2s and 2s + 1 of
// u_endpoints.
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
  gl_Position = line_corner(texelFetch(u_endpoints, 2 * edge), texelFetch(u_endpoints, 2 * edge + 1), corner.x,
                            corner.y, u_width[u_kind], v_across, v_center);
  v_kind = u_kind;
}
