// Calls with no current context do nothing and do not crash: every gl* function the OSMesa
// library exports (read from its ELF dynamic symbol table, so no entry point is missed) is called
// with all-zero arguments (null pointers, zero enums and counts, 0.0 floats) while no context is
// current, in two situations: before any context exists (each call in a child process of its own,
// so one run names every entry point that crashes), and after a context was made current, given
// state, and released (all calls in this process). Afterwards that context must draw exactly what it drew before, and
// glGetError must report GL_NO_ERROR (the context-less calls recorded nothing).
// Calling every function through one pointer type is valid on the x86-64 System V ABI: the callee
// reads its integer/pointer arguments from the six integer registers then the stack, its
// float/double arguments from xmm0-7, all of which hold zeros here; return values are ignored.
// Usage: gl_no_context LIBRARY (the libOSMesa.so.8 to probe). Exit 0 when all is well.
// Registered by tests/robustness/CMakeLists.txt (label robustness).
#include <dlfcn.h>
#include <elf.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <GL/osmesa.h>

namespace {

using AnyGlFunction = void (*)(intptr_t, intptr_t, intptr_t, intptr_t, intptr_t, intptr_t, intptr_t, intptr_t,
                               intptr_t, intptr_t, intptr_t, intptr_t, intptr_t, intptr_t, intptr_t, intptr_t, double,
                               double, double, double, double, double, double, double);

// The names of the defined, global function symbols starting with "gl" in an ELF64 shared object.
std::vector<std::string> exportedGlFunctions(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> names;
  if (file.size() < sizeof(Elf64_Ehdr)) return names;
  const auto* header = reinterpret_cast<const Elf64_Ehdr*>(file.data());
  if (std::memcmp(header->e_ident, ELFMAG, SELFMAG) != 0 || header->e_ident[EI_CLASS] != ELFCLASS64) return names;
  if (header->e_shoff + size_t(header->e_shnum) * sizeof(Elf64_Shdr) > file.size()) return names;
  const auto* sections = reinterpret_cast<const Elf64_Shdr*>(file.data() + header->e_shoff);
  for (int i = 0; i < header->e_shnum; ++i) {
    if (sections[i].sh_type != SHT_DYNSYM || sections[i].sh_link >= header->e_shnum) continue;
    const Elf64_Shdr& strings = sections[sections[i].sh_link];
    if (sections[i].sh_offset + sections[i].sh_size > file.size() || strings.sh_offset + strings.sh_size > file.size())
      return names;
    const auto* symbols = reinterpret_cast<const Elf64_Sym*>(file.data() + sections[i].sh_offset);
    size_t count = sections[i].sh_size / sizeof(Elf64_Sym);
    for (size_t s = 0; s < count; ++s) {
      const Elf64_Sym& sym = symbols[s];
      if (sym.st_shndx == SHN_UNDEF || ELF64_ST_TYPE(sym.st_info) != STT_FUNC) continue;
      if (ELF64_ST_BIND(sym.st_info) != STB_GLOBAL && ELF64_ST_BIND(sym.st_info) != STB_WEAK) continue;
      if (sym.st_name >= strings.sh_size) continue;
      const char* name = file.data() + strings.sh_offset + sym.st_name;
      if (std::strncmp(name, "gl", 2) == 0) names.emplace_back(name);
    }
  }
  return names;
}

// The deliberate type pun of the calls is exempt from clang's -fsanitize=function check.
#if defined(__clang__)
__attribute__((no_sanitize("function")))
#endif
void callWithZeros(AnyGlFunction f) {
  f(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
}

template <class F>
F symbol(void* lib, const char* name) {
  return reinterpret_cast<F>(dlsym(lib, name));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gl_no_context LIBRARY\n");
    return 2;
  }
  std::vector<std::string> names = exportedGlFunctions(argv[1]);
  void* lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!lib || names.size() < 300) {
    std::fprintf(stderr, "gl_no_context: %s: %s (%zu gl functions found)\n", argv[1], lib ? "too few exports" : dlerror(),
                 names.size());
    return 1;
  }
  auto createContext = symbol<OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext)>(lib, "OSMesaCreateContextExt");
  auto makeCurrent = symbol<GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei)>(lib, "OSMesaMakeCurrent");
  auto getCurrent = symbol<OSMesaContext (*)()>(lib, "OSMesaGetCurrentContext");
  auto destroyContext = symbol<void (*)(OSMesaContext)>(lib, "OSMesaDestroyContext");
  auto glClearColor = symbol<void (*)(GLfloat, GLfloat, GLfloat, GLfloat)>(lib, "glClearColor");
  auto glClear = symbol<void (*)(GLbitfield)>(lib, "glClear");
  auto glColor3f = symbol<void (*)(GLfloat, GLfloat, GLfloat)>(lib, "glColor3f");
  auto glBegin = symbol<void (*)(GLenum)>(lib, "glBegin");
  auto glEnd = symbol<void (*)()>(lib, "glEnd");
  auto glVertex2f = symbol<void (*)(GLfloat, GLfloat)>(lib, "glVertex2f");
  auto glFinish = symbol<void (*)()>(lib, "glFinish");
  auto glGetError = symbol<GLenum (*)()>(lib, "glGetError");
  auto glGetString = symbol<const GLubyte* (*)(GLenum)>(lib, "glGetString");

  int failures = 0;
  auto callEverything = [&](const char* when, bool isolated) {
    for (const std::string& name : names) {
      auto f = reinterpret_cast<AnyGlFunction>(dlsym(lib, name.c_str()));
      if (!f) {
        std::fprintf(stderr, "gl_no_context: %s exported but not found by dlsym\n", name.c_str());
        ++failures;
        continue;
      }
      if (isolated) {
        std::fflush(nullptr);
        pid_t child = fork();
        if (child == 0) {
          callWithZeros(f);
          _exit(getCurrent() == nullptr ? 0 : 3);
        }
        int status = 0;
        waitpid(child, &status, 0);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
          std::fprintf(stderr, "gl_no_context: %s (%s) %s\n", name.c_str(), when,
                       WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "failed in its child process");
          ++failures;
        }
        continue;
      }
      callWithZeros(f);
      if (getCurrent() != nullptr) {
        std::fprintf(stderr, "gl_no_context: %s (%s) made a context current\n", name.c_str(), when);
        ++failures;
      }
    }
    if (glGetError() != 0 || glGetString(GL_VENDOR) != nullptr) {
      std::fprintf(stderr, "gl_no_context: glGetError/glGetString answered without a context (%s)\n", when);
      ++failures;
    }
  };

  callEverything("before any context exists", true);
  if (failures) {
    std::fprintf(stderr, "gl_no_context: %d entry points crash without a context\n", failures);
    return 1;
  }

  constexpr int kSide = 16;
  std::vector<unsigned char> buffer(kSide * kSide * 4, 0);
  OSMesaContext ctx = createContext(OSMESA_RGBA, 16, 0, 0, nullptr);
  if (!ctx || !makeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
    std::fprintf(stderr, "gl_no_context: cannot create a context\n");
    return 1;
  }
  auto drawFrame = [&] {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(0, 1);
    glEnd();
    glFinish();
    return buffer;
  };
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glColor3f(1.0f, 0.0f, 0.5f);
  std::vector<unsigned char> before = drawFrame();
  makeCurrent(nullptr, nullptr, 0, 0, 0);

  callEverything("after a context was released", false);

  if (!makeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
    std::fprintf(stderr, "gl_no_context: cannot make the context current again\n");
    return 1;
  }
  if (GLenum e = glGetError(); e != 0) {
    std::fprintf(stderr, "gl_no_context: the context has error 0x%04X after context-less calls\n", e);
    ++failures;
  }
  if (drawFrame() != before) {
    std::fprintf(stderr, "gl_no_context: the context draws differently after context-less calls\n");
    ++failures;
  }
  makeCurrent(nullptr, nullptr, 0, 0, 0);
  destroyContext(ctx);
  std::printf("gl_no_context: %zu entry points called twice without a context, %d failures\n", names.size(), failures);
  return failures == 0 ? 0 : 1;
}
