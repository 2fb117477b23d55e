#version 330 core
// Flat colour for lines (trails, contact markers): no lighting, no shadow.

in vec4 v_colour;

out vec4 fragColour;

vec3 linearToSrgb(vec3 c);

void main() { fragColour = vec4(linearToSrgb(v_colour.rgb), v_colour.a); }
