// Shared shading: ambient + Lambert diffuse + a weak Blinn-Phong highlight, all in view space.
// The light sits up and to the left of the camera, so the highlight falls off a sphere's
// centre and the centre pixel keeps its hue (the render tests rely on that).
vec3 shade(vec3 base, vec3 normal, vec3 to_eye, vec3 to_light) {
  float diffuse = max(dot(normal, to_light), 0.0);
  vec3 halfway = normalize(to_light + to_eye);
  // x^64 by six squarings: a general pow is exp2(64 log2 x), several times dearer in a
  // software renderer's fragment loop
  float specular = max(dot(normal, halfway), 0.0);
  specular *= specular;
  specular *= specular;
  specular *= specular;
  specular *= specular;
  specular *= specular;
  specular *= specular;
  return base * (0.35 + 0.65 * diffuse) + vec3(0.25 * specular);
}
