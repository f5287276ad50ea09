// Occlusion queries (GL 1.5 section 4.1.6A, ARB_occlusion_query): glGenQueries,
// glDeleteQueries, glIsQuery, glBeginQuery / glEndQuery with target
// GL_SAMPLES_PASSED, glGetQueryiv and glGetQueryObject(u)iv, and their ARB
// names. The count is the core pipeline's Statistics::pixelsWritten: every
// fragment that passed all the per-fragment tests, whatever the colour and
// depth write masks (section 4.1.6A counts the fragments that pass the depth
// test; with it disabled, all that reach it). glBeginQuery and glEndQuery flush
// queued rendering so the count covers exactly the draws in between; the result
// is then available at once. Errors and their order follow Mesa's (queryobj.c).
// Consumes GlContext (context.h) and its Device; called by GL programs.
#include <algorithm>
#include <cstdint>

#include "gl/context.h"
#include "gl/draw.h"

namespace glint::gl {
namespace {

// Fragments that passed every test since the context was created.
uint64_t samplesPassedSoFar(GlContext& c) {
  flushRendering(c);
  return c.samplesPassedBeforeReset + (c.device ? c.device->statistics().pixelsWritten : 0);
}

// The query object `id` names, if glBeginQuery ever used it (null: not a query
// object).
GlContext::QueryObject* queryObject(GlContext& c, GLuint id) {
  auto it = c.queries.find(id);
  return it != c.queries.end() && it->second.begun ? &it->second : nullptr;
}

void endQuery(GlContext& c) {
  c.queries[c.activeQuery].samples = samplesPassedSoFar(c) - c.activeQueryStart;
  c.activeQuery = 0;
}

// glGetQueryObject*: the query object's result or availability, as 64 bits.
bool queryObjectValue(GlContext& c, GLuint id, GLenum pname, uint64_t* value) {
  if (c.insideBeginEnd) {
    setError(c, GL_INVALID_OPERATION);
    return false;
  }
  const GlContext::QueryObject* q = id ? queryObject(c, id) : nullptr;
  if (!q || id == c.activeQuery) {
    setError(c, GL_INVALID_OPERATION);
    return false;
  }
  switch (pname) {
    case GL_QUERY_RESULT:
      *value = q->samples;
      return true;
    case GL_QUERY_RESULT_AVAILABLE:
      *value = GL_TRUE;
      return true;  // counted at glEndQuery
    default:
      setError(c, GL_INVALID_ENUM);
      return false;
  }
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

GLINT_GL_API void GLAPIENTRY glGenQueries(GLsizei n, GLuint* ids) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
      while (c.nextQuery == 0 || c.queries.count(c.nextQuery)) ++c.nextQuery;
      ids[i] = c.nextQuery++;
      c.queries[ids[i]] = {};
    }
  });
}
GLINT_GL_ALIAS(glGenQueriesARB, glGenQueries);

GLINT_GL_API void GLAPIENTRY glDeleteQueries(GLsizei n, const GLuint* ids) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (n < 0) return setError(c, GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
      if (ids[i] == 0) continue;
      // Deleting the active query ends it (its name is free at once, as
      // section 4.1.6A allows).
      if (ids[i] == c.activeQuery) endQuery(c);
      c.queries.erase(ids[i]);
    }
  });
}
GLINT_GL_ALIAS(glDeleteQueriesARB, glDeleteQueries);

GLINT_GL_API GLboolean GLAPIENTRY glIsQuery(GLuint id) {
  return immediateReturn<GLboolean>(GL_FALSE, [&](GlContext& c) -> GLboolean {
    if (c.insideBeginEnd) {
      setError(c, GL_INVALID_OPERATION);
      return GL_FALSE;
    }
    return id != 0 && queryObject(c, id) ? GL_TRUE : GL_FALSE;
  });
}
GLINT_GL_ALIAS(glIsQueryARB, glIsQuery);

GLINT_GL_API void GLAPIENTRY glBeginQuery(GLenum target, GLuint id) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (target != GL_SAMPLES_PASSED) return setError(c, GL_INVALID_ENUM);
    // Section 4.1.6A: name zero, or a query of this target already in progress.
    if (id == 0 || c.activeQuery != 0) return setError(c, GL_INVALID_OPERATION);
    GlContext::QueryObject& q = c.queries[id];  // GL 1.5 accepts names glGenQueries did not return
    q.begun = true;
    q.samples = 0;
    c.activeQueryStart = samplesPassedSoFar(c);
    c.activeQuery = id;
  });
}
GLINT_GL_ALIAS(glBeginQueryARB, glBeginQuery);

GLINT_GL_API void GLAPIENTRY glEndQuery(GLenum target) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (target != GL_SAMPLES_PASSED) return setError(c, GL_INVALID_ENUM);
    if (c.activeQuery == 0) return setError(c, GL_INVALID_OPERATION);
    endQuery(c);
  });
}
GLINT_GL_ALIAS(glEndQueryARB, glEndQuery);

GLINT_GL_API void GLAPIENTRY glGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (target != GL_SAMPLES_PASSED) return setError(c, GL_INVALID_ENUM);
    switch (pname) {
      case GL_CURRENT_QUERY:
        *params = GLint(c.activeQuery);
        break;
      case GL_QUERY_COUNTER_BITS:
        *params = 64;
        break;  // the counter is 64 bits, as Mesa's
      default:
        setError(c, GL_INVALID_ENUM);
    }
  });
}
GLINT_GL_ALIAS(glGetQueryivARB, glGetQueryiv);

GLINT_GL_API void GLAPIENTRY glGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    uint64_t value = 0;
    // A count beyond the int range reads as the largest int (as Mesa clamps
    // it).
    if (queryObjectValue(c, id, pname, &value)) *params = GLint(std::min<uint64_t>(value, 0x7fffffff));
  });
}
GLINT_GL_ALIAS(glGetQueryObjectivARB, glGetQueryObjectiv);

GLINT_GL_API void GLAPIENTRY glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  immediate([&](GlContext& c) {
    uint64_t value = 0;
    if (queryObjectValue(c, id, pname, &value)) *params = GLuint(std::min<uint64_t>(value, 0xffffffffu));
  });
}
GLINT_GL_ALIAS(glGetQueryObjectuivARB, glGetQueryObjectuiv);
