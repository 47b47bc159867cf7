package raytracer.mesh;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import raytracer.geometry.GeometryRange;
import raytracer.geometry.TriangleMesh;
import raytracer.input.InputException;
import raytracer.input.InputFiles;
import raytracer.input.Printable;

/**
 * Reads the geometry of a Wavefront OBJ file into a {@link TriangleMesh}. Stateless; safe to call
 * from any thread.
 *
 * <p>What it reads:
 * <ul>
 *   <li>{@code v x y z} (a fourth weight and vertex colours after it are ignored), {@code vn x y z},
 *       {@code vt} (counted, so that face references to it are checked, otherwise unused);</li>
 *   <li>{@code f} with corners in every form, {@code v}, {@code v/vt}, {@code v//vn},
 *       {@code v/vt/vn}, with positive (1-based) or negative (relative: -1 is the last one
 *       defined so far) indices; a polygon of n corners becomes the fan of n - 2 triangles from its
 *       first corner;</li>
 *   <li>comments ({@code #} to the end of the line), blank lines, any run of spaces and tabs, LF,
 *       CRLF and CR-only line endings, a UTF-8 byte-order mark, a last line without a newline,
 *       numbers with exponents ({@code 1e-3}, {@code -9.28E-4});</li>
 *   <li>a file whose name ends in {@code .gz} is gunzipped first.</li>
 * </ul>
 * Ignored, since the scene language gives a mesh one material of its own: groups and objects
 * ({@code g}, {@code o}), smoothing groups ({@code s}), {@code mtllib} and {@code usemtl} (the
 * material library is not opened, so a missing one is no error), and the free-form and line
 * statements ({@code l}, {@code p}, {@code curv}...). Any other statement is an error.
 *
 * <p>Errors are reported as {@code FILE:LINE: message} through {@link ObjException}: a number that
 * is not one, a face of fewer than three corners, an index of 0, an index beyond what the file
 * defines (positive indices may refer to vertices defined further down; negative ones must refer
 * to vertices defined above), a file with no face.
 *
 * <p>The file is read through {@link InputFiles}: only a regular file, of at most
 * {@link #MAX_FILE_BYTES} bytes (after decompression). A file is taken for an OBJ file only once
 * it has shown one: a line that starts with a word that is no OBJ statement before any vertex,
 * normal, texture coordinate or face is reported as "not a Wavefront OBJ file", without quoting
 * the line (naming {@code /etc/passwd} as a mesh must not print its first line). Words quoted in
 * messages are cut to {@link #QUOTED} characters and their control characters escaped. At most
 * {@link #MAX_VERTICES} vertices (and as many normals and texture coordinates) and
 * {@link #MAX_TRIANGLES} triangles are read; past that the file is refused.
 *
 * <p>Triangles whose corners are collinear or coincide have no normal and cannot be shaded; they
 * are dropped and counted in {@link Result#degenerateDropped()}, and so are triangles too small
 * for the normal to be computed in double precision (an edge shorter than the smallest normal
 * double, {@code 2^-1022}, or a cross product of the edges that underflows to zero). A vertex that
 * a triangle uses must lie within {@link GeometryRange#MAX} of the origin; a normal of any finite
 * length is kept in direction (one too long or too short for a float is scaled first). Vertex normals are kept only when
 * every face corner names one (else the mesh is flat-shaded), and only when asked for.
 *
 * <p>Triangles keep the file's order (triangle {@code i} of the mesh is the {@code i}-th one the
 * faces give); vertices are renumbered in the order the triangles first use them, so that
 * neighbouring triangles read neighbouring memory.
 */
public final class ObjReader {

    /** What was read, and the figures of the file. */
    public record Result(TriangleMesh mesh, int vertices, int normals, int texcoords, int faces,
                         int triangles, int degenerateDropped) {
    }

    /** The most bytes an OBJ file may hold, after decompression: 1 GiB (the 1.1 M-triangle bunny is 41 MiB). */
    public static final long MAX_FILE_BYTES = 1L << 30;

    /** The most vertices (and normals, and texture coordinates) a file may define: 2^25 = 33,554,432. */
    public static final int MAX_VERTICES = 1 << 25;

    /** The most triangles the faces of a file may make: 2^25 = 33,554,432. */
    public static final int MAX_TRIANGLES = 1 << 25;

    /** The most characters of a word of the file that a message quotes. */
    public static final int QUOTED = 32;

    /** The most an OBJ file (gunzipped) may hold. */
    public static final InputFiles.Limit LIMIT = new InputFiles.Limit(MAX_FILE_BYTES, "a mesh file");

    private ObjReader() {
    }

    /**
     * Reads {@code file}; errors name it as {@code file.toString()}.
     *
     * @param keepNormals whether to keep the file's vertex normals for smooth shading
     */
    public static Result read(Path file, boolean keepNormals) throws ObjException {
        return read(file, file.toString(), keepNormals);
    }

    /** Reads {@code file}; errors name it {@code displayName}. */
    public static Result read(Path file, String displayName, boolean keepNormals) throws ObjException {
        return read(new InputFiles(), file, displayName, keepNormals);
    }

    /**
     * Reads {@code file} through {@code inputs} (which checks its kind and size and records that it
     * was read); errors name it {@code displayName}.
     */
    public static Result read(InputFiles inputs, Path file, String displayName, boolean keepNormals)
            throws ObjException {
        byte[] data;
        try {
            data = file.getFileName() != null && file.getFileName().toString().endsWith(".gz")
                    ? inputs.readGunzipped(file, LIMIT) : inputs.readBytes(file, LIMIT);
        } catch (InputException e) {
            throw unreadable(displayName, e);
        } catch (OutOfMemoryError e) {
            throw outOfMemory(displayName);
        }
        return parse(data, displayName, keepNormals);
    }

    /** The error of a mesh file that could not be read, as {@link #read(InputFiles, Path, String, boolean)} reports it. */
    public static ObjException unreadable(String displayName, InputException e) {
        return new ObjException(displayName, 0, e.kind() == InputException.Kind.NOT_FOUND ? "no such file"
                : "cannot read the file: " + e.getMessage());
    }

    /**
     * Reads the data of an OBJ file held in memory (already gunzipped, as {@link InputFiles}
     * reads a {@code .gz} file); errors name it {@code displayName}.
     */
    public static Result parseData(byte[] data, String displayName, boolean keepNormals) throws ObjException {
        try {
            return parse(data, displayName, keepNormals);
        } catch (OutOfMemoryError e) {
            throw outOfMemory(displayName);
        }
    }

    /** Reads OBJ text held in memory; errors name it {@code displayName}. */
    public static Result parse(String text, String displayName, boolean keepNormals) throws ObjException {
        return parse(text.getBytes(StandardCharsets.UTF_8), displayName, keepNormals);
    }

    static Result parse(byte[] data, String displayName, boolean keepNormals) throws ObjException {
        return parse(data, displayName, keepNormals, MAX_VERTICES, MAX_TRIANGLES);
    }

    /** {@link #parse(byte[], String, boolean)} with other count limits (tests: the real ones need gigabytes). */
    static Result parse(byte[] data, String displayName, boolean keepNormals, int maxVertices, int maxTriangles)
            throws ObjException {
        try {
            return new Parser(data, displayName, maxVertices, maxTriangles).run(keepNormals);
        } catch (OutOfMemoryError e) {
            // The arrays of a mesh near the limits need a few GiB: a smaller heap runs out while
            // they grow. What was allocated is garbage once the parse is abandoned.
            throw outOfMemory(displayName);
        }
    }

    private static ObjException outOfMemory(String file) {
        return new ObjException(file, 0, "not enough memory to read the mesh (Java may use "
                + InputFiles.size(Runtime.getRuntime().maxMemory()) + "): give it more, e.g. java -Xmx8g -jar ...");
    }

    /** The parse of one file: a cursor over its bytes and the growing arrays. */
    private static final class Parser {
        private final byte[] b;
        private final String file;
        private int pos;
        private int line = 1;
        /** Whether a vertex, normal, texture coordinate or face has been read: the file is an OBJ file. */
        private boolean isObj;

        private double[] v = new double[3 * 1024];
        private int nv3;
        private float[] vn = new float[0];
        private int nn3;
        private int nt;
        private int[] tri = new int[3 * 1024];
        private int nt3;
        private int[] triN = new int[3 * 1024];
        private boolean everyCornerHasNormal = true;
        private int faces;
        // The largest positive index seen of each kind, and the line where it was, checked at the end.
        private int maxV, maxVLine, maxN, maxNLine, maxT, maxTLine;
        // Corners of the face being read.
        private int[] cv = new int[16], cn = new int[16];

        private final int maxVertices, maxTriangles;

        Parser(byte[] data, String file, int maxVertices, int maxTriangles) {
            this.b = data;
            this.file = file;
            this.maxVertices = maxVertices;
            this.maxTriangles = maxTriangles;
            if (b.length >= 3 && (b[0] & 0xff) == 0xEF && (b[1] & 0xff) == 0xBB && (b[2] & 0xff) == 0xBF) {
                pos = 3; // a UTF-8 byte-order mark is not part of the text
            }
        }

        private ObjException error(String message) {
            return new ObjException(file, line, message);
        }

        Result run(boolean keepNormals) throws ObjException {
            int n = b.length;
            while (pos < n) {
                skipBlanks();
                if (pos >= n) {
                    break;
                }
                byte c = b[pos];
                if (isEol(c)) {
                    newline();
                    continue;
                }
                if (c == '#') {
                    skipLine();
                    continue;
                }
                int start = pos;
                while (pos < n && !isSpace(b[pos]) && !isEol(b[pos]) && b[pos] != '#') {
                    pos++;
                }
                int len = pos - start;
                if (len == 1 && c == 'v') {
                    vertex();
                } else if (len == 1 && c == 'f') {
                    face();
                } else if (len == 2 && c == 'v' && b[start + 1] == 'n') {
                    normal();
                } else if (len == 2 && c == 'v' && b[start + 1] == 't') {
                    if (nt == maxVertices) {
                        throw tooMany("texture coordinates", maxVertices);
                    }
                    nt++;
                    skipLine();
                } else {
                    String keyword = new String(b, start, Math.min(len, 4 * QUOTED), StandardCharsets.UTF_8);
                    if (!IGNORED.contains(keyword) || len > 4 * QUOTED) {
                        if (!isObj) {
                            // Perhaps not an OBJ file at all (a mesh statement naming /etc/passwd): say
                            // so without quoting a word of it.
                            throw error("not a Wavefront OBJ file: this line starts with no OBJ statement "
                                    + "and no vertex or face comes before it");
                        }
                        throw error("unknown statement " + quote(keyword));
                    }
                    skipLine();
                    continue;
                }
                isObj = true;
            }
            if (maxV > nv3 / 3) {
                line = maxVLine;
                throw error("vertex index " + maxV + " is out of range: the file has " + nv3 / 3 + " vertices");
            }
            if (maxN > nn3 / 3) {
                line = maxNLine;
                throw error("normal index " + maxN + " is out of range: the file has " + nn3 / 3 + " normals");
            }
            if (maxT > nt) {
                line = maxTLine;
                throw error("texture coordinate index " + maxT + " is out of range: the file has " + nt
                        + " texture coordinates");
            }
            if (nt3 == 0) {
                throw new ObjException(file, 0, "the file has no face");
            }
            double[] positions = Arrays.copyOf(v, nv3);
            // Drop triangles without a normal.
            int kept = 0;
            boolean normals = keepNormals && everyCornerHasNormal && nn3 > 0;
            for (int i = 0; i < nt3; i += 3) {
                for (int k = 0; k < 3; k++) {
                    inRange(positions, tri[i + k]);
                }
                if (!unusable(positions, tri[i], tri[i + 1], tri[i + 2])) {
                    if (kept != i) {
                        System.arraycopy(tri, i, tri, kept, 3);
                        if (normals) {
                            System.arraycopy(triN, i, triN, kept, 3);
                        }
                    }
                    kept += 3;
                }
            }
            int dropped = (nt3 - kept) / 3;
            if (kept == 0) {
                throw new ObjException(file, 0, "every face of the file is degenerate");
            }
            int[] triangles = Arrays.copyOf(tri, kept);
            positions = inFirstUseOrder(positions, triangles);
            TriangleMesh mesh;
            try {
                mesh = TriangleMesh.adopt(positions, triangles,
                        normals ? Arrays.copyOf(vn, nn3) : null, normals ? Arrays.copyOf(triN, kept) : null);
            } catch (IllegalArgumentException e) {
                // The checks above are those of adopt; should one still fail, it is this file's data.
                throw new ObjException(file, 0, "the mesh cannot be built: " + e.getMessage());
            }
            return new Result(mesh, nv3 / 3, nn3 / 3, nt, faces, nt3 / 3, dropped);
        }

        /**
         * Whether the triangle of vertices {@code a, b, c} cannot be shaded: degenerate by the rule
         * of {@link TriangleMesh#isDegenerate}, or too small for its normal to be computed in double
         * precision. An edge shorter than the smallest normal double ({@code 2^-1022}) in every
         * coordinate has a length whose reciprocal overflows; and the renderer takes a hit's normal
         * from the cross product of the edges from {@code a}, which must not underflow to zero.
         */
        private static boolean unusable(double[] p, int a, int b, int c) {
            int i = 3 * a, j = 3 * b, k = 3 * c;
            if (tiny(p, i, j) || tiny(p, j, k) || tiny(p, k, i)) {
                return true;
            }
            if (TriangleMesh.isDegenerate(p, a, b, c)) {
                return true;
            }
            double e1x = p[j] - p[i], e1y = p[j + 1] - p[i + 1], e1z = p[j + 2] - p[i + 2];
            double e2x = p[k] - p[i], e2y = p[k + 1] - p[i + 1], e2z = p[k + 2] - p[i + 2];
            return e1y * e2z - e1z * e2y == 0 && e1z * e2x - e1x * e2z == 0 && e1x * e2y - e1y * e2x == 0;
        }

        /** Whether the edge from vertex offset {@code i} to {@code j} is below 2^-1022 in every coordinate. */
        private static boolean tiny(double[] p, int i, int j) {
            return Math.abs(p[j] - p[i]) < Double.MIN_NORMAL && Math.abs(p[j + 1] - p[i + 1]) < Double.MIN_NORMAL
                    && Math.abs(p[j + 2] - p[i + 2]) < Double.MIN_NORMAL;
        }

        /** Refuses vertex {@code k} (0-based), which a triangle uses, if it lies beyond the geometry's range. */
        private void inRange(double[] p, int k) throws ObjException {
            for (int d = 0; d < 3; d++) {
                double x = p[3 * k + d];
                if (!GeometryRange.contains(x)) {
                    line = lineOfVertex(k);
                    throw error("vertex " + (k + 1) + " is out of the geometry's range: coordinates must not exceed "
                            + "1e100 in magnitude, found " + x);
                }
            }
        }

        /** The line of the {@code k}-th (0-based) vertex statement: the file is read again, on this error only. */
        private int lineOfVertex(int k) {
            int at = b.length >= 3 && (b[0] & 0xff) == 0xEF ? 3 : 0;
            int l = 1, seen = 0;
            boolean lineStart = true;
            for (; at < b.length; at++) {
                byte c = b[at];
                if (isEol(c)) {
                    if (c == '\r' && at + 1 < b.length && b[at + 1] == '\n') {
                        at++;
                    }
                    l++;
                    lineStart = true;
                } else if (lineStart && !isSpace(c)) {
                    lineStart = false;
                    if (c == 'v' && (at + 1 == b.length || isSpace(b[at + 1]) || isEol(b[at + 1])) && seen++ == k) {
                        return l;
                    }
                }
            }
            return 0;
        }

        /**
         * The vertices renumbered in the order the triangles first use them (those no triangle
         * uses keep their order, after the others), and {@code triangles} rewritten to match. The
         * triangles, and so the primitive numbers, keep the file's order; a triangle's vertices
         * then usually lie next to those of the triangles before it, which is what the BVH build
         * and the shading of hits read.
         */
        private static double[] inFirstUseOrder(double[] positions, int[] triangles) {
            int nv = positions.length / 3;
            int[] map = new int[nv];
            Arrays.fill(map, -1);
            int next = 0;
            for (int i = 0; i < triangles.length; i++) {
                int v = triangles[i];
                if (map[v] < 0) {
                    map[v] = next++;
                }
                triangles[i] = map[v];
            }
            double[] out = new double[positions.length];
            for (int v = 0; v < nv; v++) {
                int to = map[v] >= 0 ? map[v] : next++;
                System.arraycopy(positions, 3 * v, out, 3 * to, 3);
            }
            return out;
        }

        private static final java.util.Set<String> IGNORED = java.util.Set.of(
                "g", "o", "s", "mtllib", "usemtl", "l", "p", "vp", "cstype", "deg", "bmat", "step", "curv",
                "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "mg", "bevel", "c_interp",
                "d_interp", "lod", "usemap", "maplib", "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh");

        /** Blanks within a line; CR is a line end (alone, as old Mac files end their lines, or before LF). */
        private static boolean isSpace(byte c) {
            return c == ' ' || c == '\t' || c == '\f' || c == 0x0B;
        }

        private static boolean isEol(byte c) {
            return c == '\n' || c == '\r';
        }

        /** Steps over the line end at the cursor: LF, CRLF or CR. */
        private void newline() {
            if (b[pos] == '\r' && pos + 1 < b.length && b[pos + 1] == '\n') {
                pos++;
            }
            pos++;
            line++;
        }

        private void skipBlanks() {
            while (pos < b.length && isSpace(b[pos])) {
                pos++;
            }
        }

        private void skipLine() {
            while (pos < b.length && !isEol(b[pos])) {
                pos++;
            }
        }

        /** Whether the cursor is at the end of the statement (end of line, comment or file). */
        private boolean atEnd() {
            skipBlanks();
            return pos >= b.length || isEol(b[pos]) || b[pos] == '#';
        }

        /** Whether the cursor is at the end of a word: a blank, a line end, a comment or the end of the file. */
        private boolean atWordEnd() {
            return pos >= b.length || isSpace(b[pos]) || isEol(b[pos]) || b[pos] == '#';
        }

        private ObjException tooMany(String what, int max) {
            return error("the file has more than " + max + " " + what + ", the most a mesh may have");
        }

        private void vertex() throws ObjException {
            if (nv3 == 3 * maxVertices) {
                throw tooMany("vertices", maxVertices);
            }
            if (nv3 + 3 > v.length) {
                v = Arrays.copyOf(v, Math.min(v.length * 2, 3 * maxVertices));
            }
            v[nv3] = number("x");
            v[nv3 + 1] = number("y");
            v[nv3 + 2] = number("z");
            nv3 += 3;
            skipLine(); // optional w, or vertex colours
        }

        private void normal() throws ObjException {
            if (nn3 == 3 * maxVertices) {
                throw tooMany("normals", maxVertices);
            }
            if (nn3 + 3 > vn.length) {
                vn = Arrays.copyOf(vn, Math.min(Math.max(3 * 1024, vn.length * 2), 3 * maxVertices));
            }
            double x = number("x"), y = number("y"), z = number("z");
            // A normal is a direction: one whose length a float cannot hold (1e39, 1e-50) is scaled
            // by its largest component first. Others are stored as written.
            double m = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
            if (m > 0x1p64 || m > 0 && m < 0x1p-64) {
                x /= m;
                y /= m;
                z /= m;
            }
            vn[nn3] = (float) x;
            vn[nn3 + 1] = (float) y;
            vn[nn3 + 2] = (float) z;
            nn3 += 3;
            if (!atEnd()) {
                throw error("a normal has three coordinates");
            }
        }

        private void face() throws ObjException {
            int corners = 0;
            long before = nt3 / 3;
            while (!atEnd()) {
                if (before + corners - 1 > maxTriangles) {
                    throw error("the faces of the file make more than " + maxTriangles
                            + " triangles, the most a mesh may have");
                }
                if (corners == cv.length) {
                    cv = Arrays.copyOf(cv, corners * 2);
                    cn = Arrays.copyOf(cn, corners * 2);
                }
                cv[corners] = index(nv3 / 3, 0);
                int normal = -1;
                if (pos < b.length && b[pos] == '/') {
                    pos++;
                    if (pos < b.length && b[pos] != '/' && !isSpace(b[pos]) && !isEol(b[pos])) {
                        index(nt, 2);
                    }
                    if (pos < b.length && b[pos] == '/') {
                        pos++;
                        if (!atWordEnd()) {
                            normal = index(nn3 / 3, 1);
                        }
                    }
                }
                if (!atWordEnd()) {
                    throw error("malformed face corner: " + token(pos));
                }
                cn[corners] = normal;
                corners++;
            }
            if (corners < 3) {
                throw error("a face needs at least three corners, this one has " + corners);
            }
            if (before + corners - 2 > maxTriangles) {
                throw error("the faces of the file make more than " + maxTriangles
                        + " triangles, the most a mesh may have");
            }
            faces++;
            int need = nt3 + 3 * (corners - 2);
            if (need > tri.length) {
                int size = (int) Math.min(Math.max(need, 2L * tri.length), 3L * maxTriangles);
                tri = Arrays.copyOf(tri, size);
                triN = Arrays.copyOf(triN, size);
            }
            for (int i = 1; i + 1 < corners; i++) {
                tri[nt3] = cv[0];
                tri[nt3 + 1] = cv[i];
                tri[nt3 + 2] = cv[i + 1];
                int n0 = cn[0], n1 = cn[i], n2 = cn[i + 1];
                if (n0 < 0 || n1 < 0 || n2 < 0) {
                    everyCornerHasNormal = false;
                }
                triN[nt3] = n0;
                triN[nt3 + 1] = n1;
                triN[nt3 + 2] = n2;
                nt3 += 3;
            }
        }

        /**
         * One 1-based or negative index, returned 0-based. {@code kind}: 0 vertex, 1 normal, 2
         * texture coordinate; {@code defined}: how many of that kind are defined so far.
         */
        private int index(int defined, int kind) throws ObjException {
            int start = pos;
            boolean negative = false;
            if (pos < b.length && (b[pos] == '-' || b[pos] == '+')) {
                negative = b[pos] == '-';
                pos++;
            }
            long value = 0;
            int digits = 0;
            while (pos < b.length && b[pos] >= '0' && b[pos] <= '9') {
                value = value * 10 + (b[pos] - '0');
                if (value > Integer.MAX_VALUE) {
                    throw error("index too large: " + token(start));
                }
                pos++;
                digits++;
            }
            String what = kind == 0 ? "vertex" : kind == 1 ? "normal" : "texture coordinate";
            if (digits == 0) {
                pos = start;
                throw error("expected a " + what + " index, found " + quote(token(pos)));
            }
            if (value == 0) {
                throw error(what + " index 0 is not valid: indices start at 1 (or -1 for the last one)");
            }
            if (negative) {
                long i = defined - value;
                if (i < 0) {
                    throw error(what + " index -" + value + " is out of range: " + defined + " defined so far");
                }
                return (int) i;
            }
            int i = (int) value;
            switch (kind) {
                case 0 -> {
                    if (i > maxV) {
                        maxV = i;
                        maxVLine = line;
                    }
                }
                case 1 -> {
                    if (i > maxN) {
                        maxN = i;
                        maxNLine = line;
                    }
                }
                default -> {
                    if (i > maxT) {
                        maxT = i;
                        maxTLine = line;
                    }
                }
            }
            return i - 1;
        }

        /**
         * The word of the file that starts at {@code from} (to the next blank or line end), at most
         * {@link #QUOTED} characters of it and with its control characters escaped; "end of line"
         * when there is none.
         */
        private String token(int from) {
            int end = from;
            while (end < b.length && end - from <= 4 * QUOTED && !isSpace(b[end]) && !isEol(b[end])) {
                end++;
            }
            if (end == from) {
                return "end of line";
            }
            boolean longer = end < b.length && !isSpace(b[end]) && !isEol(b[end]);
            String word = Printable.cut(new String(b, from, end - from, StandardCharsets.UTF_8), QUOTED);
            return Printable.escape(longer && !word.endsWith("...") ? word + "..." : word);
        }

        private static String quote(String word) {
            return "'" + Printable.escape(Printable.cut(word, QUOTED)) + "'";
        }

        private static final double[] POW10 = {
            1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
            1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

        /**
         * A decimal number, correctly rounded: decimal digits that fit exactly in a double, scaled by
         * an exactly representable power of ten, give the correctly rounded result with one
         * operation (Clinger's fast path); any other number is handed to {@link Double#parseDouble}.
         */
        private double number(String what) throws ObjException {
            skipBlanks();
            int start = pos;
            int n = b.length;
            boolean negative = false;
            if (pos < n && (b[pos] == '-' || b[pos] == '+')) {
                negative = b[pos] == '-';
                pos++;
            }
            long mantissa = 0;
            int digits = 0, significant = 0, exponent = 0;
            boolean any = false;
            while (pos < n && b[pos] >= '0' && b[pos] <= '9') {
                any = true;
                if (significant < 18) {
                    mantissa = mantissa * 10 + (b[pos] - '0');
                    if (mantissa != 0) {
                        significant++;
                    }
                } else {
                    exponent++;
                    digits++;
                }
                pos++;
            }
            if (pos < n && b[pos] == '.') {
                pos++;
                while (pos < n && b[pos] >= '0' && b[pos] <= '9') {
                    any = true;
                    if (significant < 18) {
                        mantissa = mantissa * 10 + (b[pos] - '0');
                        if (mantissa != 0) {
                            significant++;
                        }
                        exponent--;
                    } else {
                        digits++;
                    }
                    pos++;
                }
            }
            boolean exact = digits == 0;
            if (any && pos < n && (b[pos] == 'e' || b[pos] == 'E')) {
                int save = pos;
                pos++;
                boolean eneg = false;
                if (pos < n && (b[pos] == '-' || b[pos] == '+')) {
                    eneg = b[pos] == '-';
                    pos++;
                }
                int e = 0, ed = 0;
                while (pos < n && b[pos] >= '0' && b[pos] <= '9') {
                    if (e < 100000) {
                        e = e * 10 + (b[pos] - '0');
                    }
                    pos++;
                    ed++;
                }
                if (ed == 0) {
                    pos = save;
                    any = false; // "1e" is not a number
                } else {
                    exponent += eneg ? -e : e;
                }
            }
            if (!any || !atWordEnd()) {
                throw error("expected the " + what + " coordinate, a number, found " + quote(token(start)));
            }
            if (exact && mantissa < (1L << 53) && exponent >= -22 && exponent <= 22) {
                double m = mantissa;
                double value = exponent >= 0 ? m * POW10[exponent] : m / POW10[-exponent];
                return negative ? -value : value;
            }
            double value = Double.parseDouble(new String(b, start, pos - start, StandardCharsets.US_ASCII));
            if (!Double.isFinite(value)) {
                throw error("the " + what + " coordinate " + token(start) + " is not a finite number");
            }
            return value;
        }
    }
}
