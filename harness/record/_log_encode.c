/*
 * The log's per-tick Foxglove messages, compiled: harness.record.writer's LocationFix and
 * FrameTransforms protobuf bytes, as the foxglove SDK encodes them (held to it byte for byte
 * by tests/record/test_log_encode.py), without building its message objects.
 *
 * location_fix(t_ns, frame_id, lat, lon, alt) -> bytes
 * frame_transforms(t_ns, parent_frame_id, ids, states) -> bytes: one FrameTransform per id
 *     and AircraftState (its pos_enu_m, heading_rad, pitch_rad, roll_rad), the rotation by
 *     foxglove_encode.enu_flu_quaternion's arithmetic, operation for operation
 *
 * The stamp of both is t_ns (log time [ns]) as foxglove_encode.timestamp splits it:
 * sec = t_ns // 10⁹, nsec = t_ns % 10⁹, each a uint32. Proto3 as the SDK writes it: fields in number order;
 * a double equal to zero (−0.0 too: it compares equal) and an empty string are left out; a
 * message field that is set is written even when empty; repeated messages one after another.
 */
#include "../_compiled.h"

#include <stdint.h>
#include <string.h>

typedef struct {
    unsigned char *p;
    Py_ssize_t n, cap;
} Buf;

static int grow(Buf *b, Py_ssize_t more) {
    if (b->n + more <= b->cap) return 0;
    Py_ssize_t cap = b->cap ? b->cap : 256;
    while (cap < b->n + more) cap *= 2;
    unsigned char *p = PyMem_Realloc(b->p, (size_t)cap);
    if (p == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    b->p = p;
    b->cap = cap;
    return 0;
}

static int put_varint(Buf *b, uint64_t v) {
    if (grow(b, 10) < 0) return -1;
    while (v >= 0x80) {
        b->p[b->n++] = (unsigned char)(v | 0x80);
        v >>= 7;
    }
    b->p[b->n++] = (unsigned char)v;
    return 0;
}

static int put_bytes(Buf *b, const void *data, Py_ssize_t n) {
    if (grow(b, n) < 0) return -1;
    memcpy(b->p + b->n, data, (size_t)n);
    b->n += n;
    return 0;
}

/* a double field (wire type 1, little-endian), left out when it compares equal to zero */
static int put_double(Buf *b, int field, double x) {
    if (x == 0.0) return 0;
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    unsigned char le[8];
    for (int k = 0; k < 8; k++) le[k] = (unsigned char)(bits >> (8 * k));
    if (put_varint(b, ((uint64_t)field << 3) | 1) < 0) return -1;
    return put_bytes(b, le, 8);
}

/* a uint32 field (wire type 0), left out when zero */
static int put_uint(Buf *b, int field, uint64_t v) {
    if (v == 0) return 0;
    if (put_varint(b, (uint64_t)field << 3) < 0) return -1;
    return put_varint(b, v);
}

/* a string field (wire type 2), left out when empty */
static int put_string(Buf *b, int field, const char *s, Py_ssize_t n) {
    if (n == 0) return 0;
    if (put_varint(b, ((uint64_t)field << 3) | 2) < 0 || put_varint(b, (uint64_t)n) < 0)
        return -1;
    return put_bytes(b, s, n);
}

/* a message field: its tag and length, then the message's own bytes from ``inner`` */
static int put_message(Buf *b, int field, const Buf *inner) {
    if (put_varint(b, ((uint64_t)field << 3) | 2) < 0 || put_varint(b, (uint64_t)inner->n) < 0)
        return -1;
    return put_bytes(b, inner->p, inner->n);
}

/* foxglove_encode.timestamp: the split of a log time [ns]: a Timestamp message's bytes into ``out`` */
static int timestamp(PyObject *t_ns, Buf *out) {
    int overflow = 0;
    long long ns = PyLong_AsLongLongAndOverflow(t_ns, &overflow);
    if (ns == -1 && PyErr_Occurred()) return -1;
    long long sec = ns / 1000000000LL, nsec = ns % 1000000000LL;
    if (nsec < 0) { /* Python's floor division and modulo */
        nsec += 1000000000LL;
        sec -= 1;
    }
    if (overflow || sec < 0 || sec > (long long)UINT32_MAX) {
        PyErr_SetString(PyExc_OverflowError, "timestamp: seconds out of range for a uint32");
        return -1;
    }
    if (put_uint(out, 1, (uint64_t)sec) < 0) return -1;
    return put_uint(out, 2, (uint64_t)nsec);
}

static PyObject *finish(Buf *b) {
    PyObject *out = PyBytes_FromStringAndSize((const char *)b->p, b->n);
    PyMem_Free(b->p);
    return out;
}

static PyObject *py_location_fix(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError, "location_fix(t_ns, frame_id, lat, lon, alt)");
        return NULL;
    }
    double x[3];
    if (arg_doubles(args + 2, 3, x) < 0) return NULL;
    Py_ssize_t n_id;
    const char *id = PyUnicode_AsUTF8AndSize(args[1], &n_id);
    if (id == NULL) return NULL;
    Buf b = {0}, stamp = {0};
    int failed = timestamp(args[0], &stamp) < 0 || put_double(&b, 1, x[0]) < 0
                 || put_double(&b, 2, x[1]) < 0 || put_double(&b, 3, x[2]) < 0
                 || put_message(&b, 6, &stamp) < 0 || put_string(&b, 7, id, n_id) < 0;
    PyMem_Free(stamp.p);
    if (failed) {
        PyMem_Free(b.p);
        return NULL;
    }
    return finish(&b);
}

static PyObject *s_pos, *s_heading, *s_pitch, *s_roll; /* interned attribute names */

/* a float attribute of a state, as float() reads it */
static int attr_double(PyObject *obj, PyObject *name, double *out) {
    PyObject *v = PyObject_GetAttr(obj, name);
    if (v == NULL) return -1;
    int r = arg_double(v, out);
    Py_DECREF(v);
    return r;
}

/* float(pos[0]), float(pos[1]), float(pos[2]) of a position vector */
static int vector3(PyObject *obj, double out[3]) {
    PyObject *pos = PyObject_GetAttr(obj, s_pos);
    if (pos == NULL) return -1;
    Py_buffer view;
    if (PyObject_GetBuffer(pos, &view, PyBUF_FORMAT | PyBUF_STRIDES) == 0) {
        int plain = view.ndim == 1 && view.format != NULL && !strcmp(view.format, "d")
                    && view.shape[0] >= 3;
        if (plain)
            for (int k = 0; k < 3; k++)
                memcpy(&out[k], (const char *)view.buf + k * view.strides[0], sizeof(double));
        PyBuffer_Release(&view);
        if (plain) {
            Py_DECREF(pos);
            return 0;
        }
    } else {
        PyErr_Clear();
    }
    for (Py_ssize_t k = 0; k < 3; k++) { /* any other sequence: item by item */
        PyObject *item = PySequence_GetItem(pos, k);
        if (item == NULL || arg_double(item, &out[k]) < 0) {
            Py_XDECREF(item);
            Py_DECREF(pos);
            return -1;
        }
        Py_DECREF(item);
    }
    Py_DECREF(pos);
    return 0;
}

/* foxglove_encode.enu_flu_quaternion; -1 with math's ValueError for an infinite angle (as
   math.cos and math.sin refuse it; NaN gives NaN) */
static int enu_flu_quaternion(double heading, double pitch, double roll, double q[4]) {
    double half_yaw = 0.5 * (M_PI / 2.0 - heading);
    if (isinf(half_yaw) || isinf(-0.5 * pitch) || isinf(0.5 * roll)) {
        PyErr_SetString(PyExc_ValueError, "math domain error");
        return -1;
    }
    double cy = cos(half_yaw), sy = sin(half_yaw);
    double cp = cos(-0.5 * pitch), sp = sin(-0.5 * pitch);
    double cr = cos(0.5 * roll), sr = sin(0.5 * roll);
    q[0] = sr * cp * cy - cr * sp * sy;
    q[1] = cr * sp * cy + sr * cp * sy;
    q[2] = cr * cp * sy - sr * sp * cy;
    q[3] = cr * cp * cy + sr * sp * sy;
    return 0;
}

/* one FrameTransform's bytes into ``out`` */
static int frame_transform(const Buf *stamp, const char *parent, Py_ssize_t n_parent,
                           PyObject *child, PyObject *state, Buf *out) {
    Py_ssize_t n_child;
    const char *child_id = PyUnicode_AsUTF8AndSize(child, &n_child);
    if (child_id == NULL) return -1;
    double pos[3], heading, pitch, roll, q[4];
    if (vector3(state, pos) < 0 || attr_double(state, s_heading, &heading) < 0
        || attr_double(state, s_pitch, &pitch) < 0 || attr_double(state, s_roll, &roll) < 0)
        return -1;
    if (enu_flu_quaternion(heading, pitch, roll, q) < 0) return -1;
    Buf translation = {0}, rotation = {0};
    int failed = put_double(&translation, 1, pos[0]) < 0 || put_double(&translation, 2, pos[1]) < 0
                 || put_double(&translation, 3, pos[2]) < 0;
    for (int k = 0; k < 4 && !failed; k++) failed = put_double(&rotation, k + 1, q[k]) < 0;
    failed = failed || put_message(out, 1, stamp) < 0 || put_string(out, 2, parent, n_parent) < 0
             || put_string(out, 3, child_id, n_child) < 0
             || put_message(out, 4, &translation) < 0 || put_message(out, 5, &rotation) < 0;
    PyMem_Free(translation.p);
    PyMem_Free(rotation.p);
    return failed ? -1 : 0;
}

static PyObject *py_frame_transforms(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 4 || !PyList_CheckExact(args[2]) || !PyList_CheckExact(args[3])
        || PyList_GET_SIZE(args[2]) != PyList_GET_SIZE(args[3])) {
        PyErr_SetString(PyExc_TypeError, "frame_transforms(t_ns, parent_frame_id, ids: list, "
                                         "states: list of the same length)");
        return NULL;
    }
    Py_ssize_t n_parent;
    const char *parent = PyUnicode_AsUTF8AndSize(args[1], &n_parent);
    if (parent == NULL) return NULL;
    Buf b = {0}, stamp = {0}, one = {0};
    int failed = timestamp(args[0], &stamp) < 0;
    for (Py_ssize_t i = 0; i < PyList_GET_SIZE(args[2]) && !failed; i++) {
        one.n = 0;
        failed = frame_transform(&stamp, parent, n_parent, PyList_GET_ITEM(args[2], i),
                                 PyList_GET_ITEM(args[3], i), &one) < 0
                 || put_message(&b, 1, &one) < 0;
    }
    PyMem_Free(stamp.p);
    PyMem_Free(one.p);
    if (failed) {
        PyMem_Free(b.p);
        return NULL;
    }
    return finish(&b);
}

static PyMethodDef methods[] = {
    {"location_fix", (PyCFunction)(void (*)(void))py_location_fix, METH_FASTCALL,
     "location_fix(t_ns, frame_id, lat, lon, alt) -> a foxglove LocationFix's bytes."},
    {"frame_transforms", (PyCFunction)(void (*)(void))py_frame_transforms, METH_FASTCALL,
     "frame_transforms(t_ns, parent_frame_id, ids, states) -> a foxglove FrameTransforms' "
     "bytes: each aircraft's ENU to body transform."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_log_encode",
                                    "The log's per-tick Foxglove messages, compiled.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__log_encode(void) {
    s_pos = PyUnicode_InternFromString("pos_enu_m");
    s_heading = PyUnicode_InternFromString("heading_rad");
    s_pitch = PyUnicode_InternFromString("pitch_rad");
    s_roll = PyUnicode_InternFromString("roll_rad");
    if (s_pos == NULL || s_heading == NULL || s_pitch == NULL || s_roll == NULL) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    if (add_constants(m, 0, NULL, NULL) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
