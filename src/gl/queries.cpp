// Query objects: occlusion queries (GL 1.5 section 4.1.6A, ARB_occlusion_query; GL 3.3's
// GL_ANY_SAMPLES_PASSED), timer queries (GL 3.3 section 2.14: GL_TIME_ELAPSED with
// glBeginQuery, glQueryCounter(GL_TIMESTAMP), glGetQueryObject(u)i64v) and conditional
// rendering over an occlusion query (GL 3.0 section 2.14, glBeginConditionalRender). The
// occlusion count is the core pipeline's Statistics::pixelsWritten: every fragment that passed
// all the per-fragment tests, whatever the colour and depth write masks (section 4.1.6A counts
// the fragments that pass the depth test; with it disabled, all that reach it). glBeginQuery and
// glEndQuery flush queued rendering so the count (or time) covers exactly the commands in
// between; the result is then available at once, so the four conditional render modes (wait or
// not, by region or not) behave alike. Time is std::chrono::steady_clock in nanoseconds. Errors
// and their order follow Mesa's (queryobj.c, condrender.c); in a core context a name glGenQueries
// did not return is INVALID_OPERATION. Consumes GlContext (context.h) and its Device; called by
// GL programs, and by draw.cpp / state.cpp / clear_buffer.cpp (conditionalRenderPasses).
#include <algorithm>
#include <chrono>
#include <cstdint>

#include "gl/context.h"
#include "gl/draw.h"
#include "gl/transform_feedback.h"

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

bool occlusionTarget(GLenum t) { return t == GL_SAMPLES_PASSED || t == GL_ANY_SAMPLES_PASSED; }

// The active-query slot of a glBeginQuery target (null: not a query target). SAMPLES_PASSED and
// ANY_SAMPLES_PASSED share one, as in Mesa.
GLuint* activeSlot(GlContext& c, GLenum target) {
  if (occlusionTarget(target)) return &c.activeQuery;
  if (target == GL_TIME_ELAPSED) return &c.core30.activeTimerQuery;
  return feedbackQuerySlot(c, target);  // PRIMITIVES_GENERATED, TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN
}

// Whether `id` is the query in progress of some target.
bool queryInProgress(GlContext& c, GLuint id) {
  return id == c.activeQuery || id == c.core30.activeTimerQuery || id == *feedbackQuerySlot(c, GL_PRIMITIVES_GENERATED) ||
         id == *feedbackQuerySlot(c, GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
}

void endQuery(GlContext& c, GLuint* slot) {
  GlContext::QueryObject& q = c.queries[*slot];
  if (slot == &c.activeQuery) {
    const uint64_t samples = samplesPassedSoFar(c) - c.activeQueryStart;
    q.samples = q.target == GL_ANY_SAMPLES_PASSED ? (samples > 0 ? 1 : 0) : samples;
  } else if (slot != &c.core30.activeTimerQuery) {
    q.samples = feedbackQueryCount(c, q.target) - q.samples;  // glBeginQuery kept the count there
  } else {
    flushRendering(c);
    q.samples = timestampNanoseconds() - c.core30.timerStart;
  }
  *slot = 0;
}

// glGetQueryObject*: the query object's result or availability, as 64 bits.
bool queryObjectValue(GlContext& c, GLuint id, GLenum pname, uint64_t* value) {
  if (c.insideBeginEnd) {
    setError(c, GL_INVALID_OPERATION);
    return false;
  }
  const GlContext::QueryObject* q = id ? queryObject(c, id) : nullptr;
  if (!q || queryInProgress(c, id)) {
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

// A name a query command may use: in a core context only those glGenQueries returned.
bool knownQueryName(GlContext& c, GLuint id) { return !coreProfile(c) || c.queries.count(id) != 0; }

}  // namespace

bool conditionalRenderPasses(GlContext& c) {
  if (c.core30.conditionalQuery == 0) return true;
  auto it = c.queries.find(c.core30.conditionalQuery);
  return it == c.queries.end() || it->second.samples != 0;
}

uint64_t timestampNanoseconds() {
  return uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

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
      if (ids[i] == c.activeQuery) endQuery(c, &c.activeQuery);
      if (ids[i] == c.core30.activeTimerQuery) endQuery(c, &c.core30.activeTimerQuery);
      for (GLenum t : {GL_PRIMITIVES_GENERATED, GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN})
        if (ids[i] == *feedbackQuerySlot(c, t)) endQuery(c, feedbackQuerySlot(c, t));
      if (ids[i] == c.core30.conditionalQuery) c.core30.conditionalQuery = 0;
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
    GLuint* slot = activeSlot(c, target);
    if (!slot) return setError(c, GL_INVALID_ENUM);
    // Section 4.1.6A: name zero, or a query of this target already in progress; GL 3.3: a query
    // in progress on another target, or one of another type.
    if (id == 0 || *slot != 0 || !knownQueryName(c, id)) return setError(c, GL_INVALID_OPERATION);
    if (queryInProgress(c, id)) return setError(c, GL_INVALID_OPERATION);
    GlContext::QueryObject& q = c.queries[id];  // GL 1.5 accepts names glGenQueries did not return
    if (q.begun && q.target != target) return setError(c, GL_INVALID_OPERATION);
    q.begun = true;
    q.target = target;
    q.samples = 0;
    if (slot == &c.activeQuery) {
      c.activeQueryStart = samplesPassedSoFar(c);
    } else if (slot != &c.core30.activeTimerQuery) {
      q.samples = feedbackQueryCount(c, target);  // the count at the start, until glEndQuery
    } else {
      flushRendering(c);
      c.core30.timerStart = timestampNanoseconds();
    }
    *slot = id;
  });
}
GLINT_GL_ALIAS(glBeginQueryARB, glBeginQuery);

GLINT_GL_API void GLAPIENTRY glEndQuery(GLenum target) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    GLuint* slot = activeSlot(c, target);
    if (!slot) return setError(c, GL_INVALID_ENUM);
    if (*slot == 0 || c.queries[*slot].target != target) return setError(c, GL_INVALID_OPERATION);
    endQuery(c, slot);
  });
}
GLINT_GL_ALIAS(glEndQueryARB, glEndQuery);

GLINT_GL_API void GLAPIENTRY glQueryCounter(GLuint id, GLenum target) {
  immediate([=](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    if (target != GL_TIMESTAMP) return setError(c, GL_INVALID_ENUM);
    if (id == 0 || !knownQueryName(c, id) || queryInProgress(c, id)) return setError(c, GL_INVALID_OPERATION);
    GlContext::QueryObject& q = c.queries[id];
    if (q.begun && q.target != GL_TIMESTAMP) return setError(c, GL_INVALID_OPERATION);
    flushRendering(c);  // the time at which the commands before it are complete
    q.begun = true;
    q.target = GL_TIMESTAMP;
    q.samples = timestampNanoseconds();
  });
}

GLINT_GL_API void GLAPIENTRY glGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  immediate([&](GlContext& c) {
    if (c.insideBeginEnd) return setError(c, GL_INVALID_OPERATION);
    GLuint* slot = activeSlot(c, target);
    if (!slot && target != GL_TIMESTAMP) return setError(c, GL_INVALID_ENUM);
    switch (pname) {
      case GL_CURRENT_QUERY:
        // No query is ever in progress for GL_TIMESTAMP.
        *params = slot && *slot && c.queries[*slot].target == target ? GLint(*slot) : 0;
        break;
      case GL_QUERY_COUNTER_BITS:
        *params = 64;
        break;  // the counters are 64 bits, as Mesa's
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

GLINT_GL_API void GLAPIENTRY glGetQueryObjecti64v(GLuint id, GLenum pname, GLint64* params) {
  immediate([&](GlContext& c) {
    uint64_t value = 0;
    if (queryObjectValue(c, id, pname, &value)) *params = GLint64(std::min<uint64_t>(value, uint64_t(INT64_MAX)));
  });
}
GLINT_GL_ALIAS(glGetQueryObjecti64vEXT, glGetQueryObjecti64v);
GLINT_GL_API void GLAPIENTRY glGetQueryObjectui64v(GLuint id, GLenum pname, GLuint64* params) {
  immediate([&](GlContext& c) {
    uint64_t value = 0;
    if (queryObjectValue(c, id, pname, &value)) *params = value;
  });
}
GLINT_GL_ALIAS(glGetQueryObjectui64vEXT, glGetQueryObjectui64v);

GLINT_GL_API void GLAPIENTRY glBeginConditionalRender(GLuint id, GLenum mode) {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    // Already active comes first (Mesa's order), then the query and the mode.
    if (c.core30.conditionalQuery != 0) return setError(c, GL_INVALID_OPERATION);
    auto it = id ? c.queries.find(id) : c.queries.end();
    if (it == c.queries.end()) return setError(c, GL_INVALID_VALUE);
    if (mode != GL_QUERY_WAIT && mode != GL_QUERY_NO_WAIT && mode != GL_QUERY_BY_REGION_WAIT &&
        mode != GL_QUERY_BY_REGION_NO_WAIT)
      return setError(c, GL_INVALID_ENUM);
    // The query must have been ended (section 2.14) and count samples.
    if (!it->second.begun || queryInProgress(c, id) || !occlusionTarget(it->second.target))
      return setError(c, GL_INVALID_OPERATION);
    c.core30.conditionalQuery = id;
    c.core30.conditionalMode = mode;
  });
}
GLINT_GL_ALIAS(glBeginConditionalRenderNV, glBeginConditionalRender);
GLINT_GL_API void GLAPIENTRY glEndConditionalRender() {
  listable([=](GlContext& c) {
    if (!beginStateChange(c)) return;
    if (c.core30.conditionalQuery == 0) return setError(c, GL_INVALID_OPERATION);
    c.core30.conditionalQuery = 0;
    c.core30.conditionalMode = 0;
  });
}
GLINT_GL_ALIAS(glEndConditionalRenderNV, glEndConditionalRender);
