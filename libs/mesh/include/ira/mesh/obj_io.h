#pragma once
// Wavefront OBJ reading and writing for Mesh: positions, UVs, normals, polygons of any size with
// their per-corner indices (UV seams and hard edges survive), usemtl groups and mtllib.
//
// What the reader accepts (anything else is an error naming the file and the line):
//   v x y z [w]            position; w ignored. Vertex colours "v x y z r g b [a]" are tolerated
//                          and ignored, so 3, 4, 6 or 7 numbers.
//   vt u [v [w]]           texture coordinate; v defaults to 0, w ignored.
//   vn x y z               normal, stored as written (not renormalised).
//   f c1 c2 c3 ...         polygon with >= 3 corners, each v, v/vt, v//vn or v/vt/vn (one format
//                          per face); indices 1-based, or negative = relative to the last element
//                          defined so far. An index must refer to an element defined above it.
//                          "fo" is read as "f".
//   usemtl name            following faces use material `name` (rest of the line, trimmed;
//                          spaces inside kept). A bare "usemtl" means no material.
//                          Mesh::materials lists names in first use by a face.
//   mtllib file...         rest of the line into Mesh::materialLibrary; several mtllib statements
//                          are joined with a space, as OBJ allows several files on one line.
//   ignored:               o, g, s, l (polylines), p (points), vp, csh, and the free-form
//                          geometry statements (cstype, deg, bmat, step, curv, curv2, surf, parm,
//                          trim, hole, scrv, sp, end, con, mg, bevel, c_interp, d_interp, lod,
//                          usemap, maplib, shadow_obj, trace_obj, ctech, stech).
//   errors:                any other statement (e.g. "call", garbage), control bytes such as NUL
//                          (binary files), bad or non-finite numbers, zero or out-of-range
//                          indices, mixed corner formats in a face, faces with < 3 corners, a
//                          material name ending in '\', and a file with no v and no f at all.
// Lexical rules: '#' starts a comment anywhere on a line, up to the end of that physical line
// (a '\' inside a comment does not continue it); a '\' followed only by blanks before the line
// end joins the next line; LF and CRLF line ends; blanks are space, tab and CR. Numbers are
// parsed with std::from_chars (correctly rounded to float; a leading '+' is accepted); values
// too small for a float are flushed to zero, values too large are an error. NUL or 0x1A bytes at
// the very end of the file (padding that some exporters, e.g. ZBrush, leave) are dropped.
// Based on: the Wavefront "Object Files (.obj)" specification, Appendix B1 of the Advanced
// Visualizer manual.

#include <filesystem>
#include <string>
#include <string_view>

#include "ira/core/error.h"
#include "ira/mesh/mesh.h"

namespace ira::mesh {

// Reads an OBJ file (one read of the whole file, then parsed in memory). On success the mesh
// passes Mesh::validate(). Errors: kNotFound when the file is missing, kIo when unreadable,
// kInvalidInput for bad content with message "path:line: what was expected", e.g.
// "head.obj:1234: expected 3 numbers after 'v', got 2", and "empty OBJ" when the file defines no
// vertex and no face.
Expected<Mesh> readObj(const std::filesystem::path& path);

// Parses OBJ text already in memory; sourceName stands for the file in error messages.
// Same rules and errors as readObj. `text` need not be NUL-terminated.
Expected<Mesh> readObjFromMemory(std::string_view text, const std::string& sourceName);

// What writeObj writes besides positions and faces.
struct ObjWriteOptions {
  bool writeNormals = true;    // vn lines and the /vn part of face corners, when the mesh has them
  bool writeUvs = true;        // vt lines and the /vt part of face corners, when the mesh has them
  bool writeMaterials = true;  // mtllib and usemtl statements
  std::string header;          // written first as comment lines ("# " added to each line)
};

// Writes mesh as OBJ text, atomically (ira::writeFileAtomic: on any failure no file and no
// temporary file is left, and an existing file at path is kept unchanged). Floats are printed in
// the shortest form that reads back bit-identical, indices as 1-based absolute; per-corner UV
// and normal indices, usemtl groups (in face order) and mtllib are kept, so
// readObj(path) == mesh for every mesh that readObj produces. A face without a material that
// follows faces with one is written after a bare "usemtl".
// Errors (kInvalidInput, naming path): mesh.validate() fails; a face has UVs (or normals) on some
// corners only, which OBJ cannot store; a material name or the material library is empty or
// holds a newline, '#', a control byte, leading/trailing blanks or a trailing '\'.
// kIo when the file cannot be written.
Status writeObj(const std::filesystem::path& path, const Mesh& mesh,
                const ObjWriteOptions& options = {});

// The text that writeObj would write, in memory. Same errors, without a file name.
Expected<std::string> writeObjToString(const Mesh& mesh, const ObjWriteOptions& options = {});

}  // namespace ira::mesh
