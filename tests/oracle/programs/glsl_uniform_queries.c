/* glsl_uniform_queries.c - uniform introspection and glUniform* type checks on arrays, structs
 * and arrays of structs (GLSL 1.20): GL_ACTIVE_UNIFORMS / _MAX_LENGTH, each active uniform's
 * name (sorted: the order is the implementation's), size, type and location, locations of
 * members and elements ("lights[1].col[1]", "w[2]", past the end "w[3]"), the error of each
 * glUniform* call whose type or count does not fit (GL 2.1 section 2.15.3), glGetUniform*
 * of array elements, ivec and mat3 arrays, and an unknown location; then a plain triangle. */
#include "glsl_oracle.h"
static const char *vs = "#version 120\nstruct L { vec3 dir; float power; vec4 col[2]; };\nuniform L lights[2];\nuniform mat3 rot[2];\nuniform float w[3];\nuniform ivec2 iv;\nuniform bool flag;\nuniform vec2 bv;\nvoid main(){ vec3 d = vec3(0.0); for (int i=0;i<2;i++) d += rot[i]*lights[i].dir*lights[i].power + lights[i].col[1].rgb; gl_FrontColor = vec4(d*(w[0]+w[1]+w[2]) + vec3(float(iv.x+iv.y)), flag ? 1.0 : bv.x); gl_Position = ftransform(); }\n";
static const char *fs = "#version 120\nuniform sampler2D tex;\nvoid main(){ gl_FragColor = gl_Color * texture2D(tex, vec2(0.5)); }\n";
void draw(void){
  glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint p = glslProgram("uq", vs, fs, NULL);
  GLint n, maxLen; glGetProgramiv(p, GL_ACTIVE_UNIFORMS, &n); glGetProgramiv(p, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLen);
  printf("active %d maxlen %d\n", n, maxLen);
  char names[64][64]; int cnt = 0;
  for (int i=0;i<n;i++){ char name[128]; GLint size; GLenum type; glGetActiveUniform(p, i, sizeof name, NULL, &size, &type, name); strcpy(names[cnt++], name); }
  /* sort for order independence */
  for (int i=0;i<cnt;i++) for (int j=i+1;j<cnt;j++) if (strcmp(names[i],names[j])>0){ char t[64]; strcpy(t,names[i]); strcpy(names[i],names[j]); strcpy(names[j],t);}
  for (int i=0;i<cnt;i++){
    GLint loc = glGetUniformLocation(p, names[i]), size = 0; GLenum type = 0; char name[128];
    for (int k=0;k<n;k++){ GLint s2; GLenum t2; glGetActiveUniform(p, k, sizeof name, NULL, &s2, &t2, name); if (!strcmp(name, names[i])) { size = s2; type = t2; } }
    printf("%s loc>=0 %d size %d type 0x%x\n", names[i], loc>=0, size, type);
  }
  const char *q[] = {"lights[1].col[1]","lights[1].col","lights[0].dir","lights","rot[1]","rot","w[2]","w[3]","iv","flag","tex",0};
  for (int i=0;q[i];i++) printf("loc %s %d\n", q[i], glGetUniformLocation(p,q[i])>=0);
  GLint w = glGetUniformLocation(p, "w"), iv = glGetUniformLocation(p,"iv"), flag = glGetUniformLocation(p,"flag"), tex = glGetUniformLocation(p,"tex"), bv = glGetUniformLocation(p,"bv"), rot = glGetUniformLocation(p,"rot");
  glUniform1f(w, 1.0f); printf("1f w %x\n", glGetError());
  glUniform1i(w, 1); printf("1i w %x\n", glGetError());
  float three[3] = {1,2,3}; glUniform1fv(w, 3, three); printf("1fv3 w %x\n", glGetError());
  glUniform1fv(w, 5, three); printf("1fv5 w %x\n", glGetError());
  glUniform2f(iv, 1, 2); printf("2f iv %x\n", glGetError());
  glUniform2i(iv, 1, 2); printf("2i iv %x\n", glGetError());
  glUniform1i(flag, 1); printf("1i flag %x\n", glGetError());
  glUniform1f(flag, 1); printf("1f flag %x\n", glGetError());
  glUniform2i(bv, 1, 1); printf("2i bv(bvec? vec2) %x\n", glGetError());
  glUniform1f(tex, 0); printf("1f tex %x\n", glGetError());
  glUniform2i(tex, 0, 0); printf("2i tex %x\n", glGetError());
  glUniform1i(tex, 0); printf("1i tex %x\n", glGetError());
  float m[18] = {1,0,0,0,1,0,0,0,1, 1,0,0,0,1,0,0,0,1};
  glUniformMatrix3fv(rot, 2, GL_FALSE, m); printf("m3 rot %x\n", glGetError());
  glUniformMatrix4fv(rot, 1, GL_FALSE, m); printf("m4 rot %x\n", glGetError());
  glUniform3fv(rot, 1, m); printf("3fv rot %x\n", glGetError());
  GLint wi[3]; glUniform1fv(w, 3, three); GLfloat wf[3]; glGetUniformfv(p, glGetUniformLocation(p,"w[1]"), wf); printf("get w[1] %d\n", (int)wf[0]);
  glGetUniformiv(p, w, wi); printf("getiv w %d\n", wi[0]);
  glUniform2i(iv, 7, 9); glGetUniformfv(p, iv, wf); printf("get iv %d %d\n", (int)wf[0], (int)wf[1]);
  glGetUniformfv(p, rot, m); printf("get rot %d %d\n", (int)m[0], (int)m[1]);
  glGetUniformfv(p, 9999, wf); printf("get bad %x\n", glGetError());
  /* Something to see: the image proves nothing here, stdout does. */
  glUseProgram(0);
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.6f, 0.2f);
  glVertex2f(-0.7f, -0.6f); glVertex2f(0.8f, -0.5f); glVertex2f(0.1f, 0.75f);
  glEnd();
}
