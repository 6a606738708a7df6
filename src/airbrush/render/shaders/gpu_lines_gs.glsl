// The geometry-shader line method: each triangle with its three neighbours (triangles_adjacency) finds its
// silhouette, boundary and crease edges with the same semantics as the CPU pass, and emits each as a quad.
// Vertices 0, 2, 4 are the triangle; 1, 3, 5 the far vertices across edges 0-2, 2-4, 4-0 (a neighbour
// equal to the triangle's own third vertex marks a boundary).
layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 12) out;
in vec3 v_position[];
uniform bool u_orthographic;
uniform vec3 u_eye;      // mesh coordinates
uniform vec3 u_forward;  // mesh coordinates
uniform vec3 u_light;    // towards the light, mesh coordinates
uniform float u_crease_cos;
uniform int u_kinds;     // bit k: emit kind k in this pass
uniform float u_width[6];
out float v_across;
out vec4 v_center;
flat out int v_kind;

bool facing(vec3 n, vec3 p) { return u_orthographic ? dot(n, -u_forward) > 0.0 : dot(n, u_eye - p) > 0.0; }
bool before(vec3 a, vec3 b) { return a.x != b.x ? a.x < b.x : (a.y != b.y ? a.y < b.y : a.z < b.z); }

void emit_edge(vec3 a, vec3 b, int kind) {
  if ((u_kinds & (1 << kind)) == 0) return;
  vec4 c0 = u_mvp * vec4(a, 1.0), c1 = u_mvp * vec4(b, 1.0);
  for (int k = 0; k < 4; ++k) {
    float along = float(k / 2), side = (k % 2 == 0) ? -1.0 : 1.0;
    gl_Position = line_corner(c0, c1, along, side, u_width[kind], v_across, v_center);
    v_kind = kind;
    EmitVertex();
  }
  EndPrimitive();
}

void main() {
  vec3 p[3] = vec3[3](v_position[0], v_position[2], v_position[4]);
  vec3 q[3] = vec3[3](v_position[1], v_position[3], v_position[5]);
  vec3 n = normalize(cross(p[1] - p[0], p[2] - p[0]));
  bool front = facing(n, p[0]);
  for (int i = 0; i < 3; ++i) {
    vec3 a = p[i], b = p[(i + 1) % 3], own = p[(i + 2) % 3], far = q[i];
    if (far == own) {
      emit_edge(a, b, 2);  // boundary
      continue;
    }
    vec3 m = normalize(cross(a - b, far - b));  // the neighbour (b, a, far), counter-clockwise
    bool other = facing(m, a);
    if (front != other) {
      if (front) emit_edge(a, b, dot(n + m, u_light) > 0.0 ? 0 : 1);  // once: from the front face
    } else if (front && dot(n, m) <= u_crease_cos && before(own, far)) {
      emit_edge(a, b, dot(n, far - a) < 0.0 ? 4 : 5);  // convex: ridge, else valley
    }
  }
}
