#version 330 core
// Depth-only pass into the shadow map: the depth test writes all that is needed.
void main() {}
