{
  "version": 3,
  "light": [
    -0.45,
    0.55,
    0.7
  ],
  "background": "#f4eee6",
  "blur_pixels": 0.8,
  "shading": {
    "source": "palette",
    "size": 512,
    "parameterization": "orthographic",
    "palette": {
      "stops": [
        {
          "color": "#8c6672",
          "t": 0.12
        },
        {
          "color": "#d9a387",
          "t": 0.55
        },
        {
          "color": "#f6d5bd",
          "t": 0.93
        }
      ],
      "highlight": {
        "color": "#fff3e8",
        "shininess": 28.0,
        "strength": 0.4
      }
    },
    "rim": {
      "width_degrees": 26.0,
      "softness": 0.9,
      "strength": 0.4,
      "warm": "#93533a",
      "cool": "#4f3f66"
    },
    "blur_degrees": 0.0,
    "rotate_degrees": 0.0,
    "recolor": null
  },
  "lines": {
    "contours": "smooth",
    "contour_profile": "centred",
    "crease_degrees": 50.0,
    "crease_low_degrees": 35.0,
    "min_length_pixels": 4.0,
    "taper_pixels": 10.0,
    "warm_blend": 0.15,
    "width_by_depth": 0.0,
    "width_by_curvature": 0.0,
    "hidden_opacity": 0.0,
    "hidden_dash_pixels": 0.0,
    "suggestive_threshold": 20.0,
    "curvature_threshold": 12.0,
    "curvature_low_threshold": 8.0,
    "valley": {
      "enabled": true,
      "color": "#3a2c55",
      "width": 2.4,
      "opacity": 0.78,
      "softness": 0.75
    },
    "ridge": {
      "enabled": true,
      "color": "#6e3520",
      "width": 2.4,
      "opacity": 0.72,
      "softness": 0.75
    },
    "silhouette_cool": {
      "enabled": true,
      "color": "#3a2c55",
      "width": 3.4,
      "opacity": 0.95,
      "softness": 0.6
    },
    "silhouette_warm": {
      "enabled": true,
      "color": "#6e3520",
      "width": 3.4,
      "opacity": 0.92,
      "softness": 0.6
    },
    "boundary": {
      "enabled": true,
      "color": "#4a2c2c",
      "width": 2.6,
      "opacity": 0.85,
      "softness": 0.6
    },
    "nonmanifold": {
      "enabled": true,
      "color": "#4a2c2c",
      "width": 2.0,
      "opacity": 0.7,
      "softness": 0.6
    },
    "suggestive": {
      "enabled": false,
      "color": "#3a2c55",
      "width": 2.0,
      "opacity": 0.55,
      "softness": 0.8
    },
    "curvature_valley": {
      "enabled": false,
      "color": "#3a2c55",
      "width": 2.2,
      "opacity": 0.55,
      "softness": 0.8
    },
    "curvature_ridge": {
      "enabled": false,
      "color": "#6e3520",
      "width": 2.2,
      "opacity": 0.5,
      "softness": 0.8
    },
    "intersection": {
      "enabled": false,
      "color": "#4a2c3c",
      "width": 2.2,
      "opacity": 0.85,
      "softness": 0.6
    },
    "part_boundary": {
      "enabled": false,
      "color": "#4a2c3c",
      "width": 1.8,
      "opacity": 0.75,
      "softness": 0.7
    },
    "self_intersections": false
  },
  "parts": []
}
