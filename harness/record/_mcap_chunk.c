/*
 * The open MCAP chunk's messages, compiled: harness.record.mcap_fast.FastWriter appends each
 * message record here instead of through mcap's ChunkBuilder, and moves what accumulated into
 * the ChunkBuilder and the writer's Statistics (take()) before anything else reads or writes
 * them (a channel or schema registered, the chunk closed). The records are the bytes
 * mcap.records.Message.write makes; tests/record/test_mcap_fast.py holds the file to the stock
 * writer's byte for byte.
 *
 * Accumulator()
 *   .add(channel_id, log_time, data, publish_time, sequence) -> True once the chunk, with the
 *       bytes before the accumulation began (rebase), exceeds the limit; None (nothing
 *       added, no error) for what it does not take (a value out of a field's range, data not
 *       bytes): the caller writes that one through the Python path
 *   .take() -> (records, count, start, end, indexes, counts): the accumulated records' bytes,
 *       their number, the least and greatest log time, [(channel_id, [(log_time, offset),
 *       ...]), ...] and [(channel_id, count), ...] with the channels in the order first seen
 *       (offsets from the chunk's start: base + the record's place); then empty again, with
 *       the base moved past the records taken
 *   .rebase(base, limit): the chunk's bytes so far [B] and the size past which it is full
 *   .count: messages accumulated
 */
#include "../_compiled.h"

#include <stdint.h>
#include <string.h>

#define OPCODE_MESSAGE 0x05
#define HEADER_BYTES 31 /* opcode, record length, channel, sequence, log and publish time */
#define FIXED_BYTES 22  /* the record's fields before the data */
#define N_CHANNELS 65536

typedef struct {
    uint64_t *t, *offset;
    Py_ssize_t n, cap;
} Index;

typedef struct {
    PyObject_HEAD
    unsigned char *buf;
    Py_ssize_t n, cap;
    Py_ssize_t base, limit;
    Py_ssize_t count;
    uint64_t start, end;
    Index *index;      /* by channel id, allocated at the first message of the channel */
    uint16_t *order;   /* channel ids in the order first seen since the last take() */
    Py_ssize_t n_order;
} Accumulator;

static int grow_bytes(Accumulator *a, Py_ssize_t more) {
    if (a->n + more <= a->cap) return 0;
    Py_ssize_t cap = a->cap ? a->cap : 64 * 1024;
    while (cap < a->n + more) cap *= 2;
    unsigned char *p = PyMem_Realloc(a->buf, (size_t)cap);
    if (p == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    a->buf = p;
    a->cap = cap;
    return 0;
}

static int index_append(Index *x, uint64_t t, uint64_t offset) {
    if (x->n == x->cap) {
        Py_ssize_t cap = x->cap ? 2 * x->cap : 256;
        uint64_t *nt = PyMem_Realloc(x->t, (size_t)cap * sizeof(uint64_t));
        if (nt == NULL) return PyErr_NoMemory(), -1;
        x->t = nt;
        uint64_t *no = PyMem_Realloc(x->offset, (size_t)cap * sizeof(uint64_t));
        if (no == NULL) return PyErr_NoMemory(), -1;
        x->offset = no;
        x->cap = cap;
    }
    x->t[x->n] = t;
    x->offset[x->n] = offset;
    x->n++;
    return 0;
}

static void put_le(unsigned char *p, uint64_t v, int bytes) {
    for (int k = 0; k < bytes; k++) p[k] = (unsigned char)(v >> (8 * k));
}

/* an int argument in [0, max], as struct.pack takes it; 0 when it is not one (no error) */
static int arg_uint(PyObject *x, uint64_t max, uint64_t *out) {
    if (!PyLong_Check(x)) return 0;
    int overflow = 0;
    long long v = PyLong_AsLongLongAndOverflow(x, &overflow);
    if (v == -1 && PyErr_Occurred()) {
        PyErr_Clear();
        return 0;
    }
    if (overflow > 0) { /* beyond a long long: a uint64 perhaps */
        unsigned long long u = PyLong_AsUnsignedLongLong(x);
        if (u == (unsigned long long)-1 && PyErr_Occurred()) {
            PyErr_Clear();
            return 0;
        }
        if ((uint64_t)u > max) return 0;
        *out = (uint64_t)u;
        return 1;
    }
    if (overflow < 0 || v < 0 || (uint64_t)v > max) return 0;
    *out = (uint64_t)v;
    return 1;
}

static PyObject *acc_add(Accumulator *a, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError,
                        "add(channel_id, log_time, data, publish_time, sequence)");
        return NULL;
    }
    uint64_t channel, log_time, publish_time, sequence;
    if (!arg_uint(args[0], UINT16_MAX, &channel) || !arg_uint(args[1], UINT64_MAX, &log_time)
        || !PyBytes_CheckExact(args[2]) || !arg_uint(args[3], UINT64_MAX, &publish_time)
        || !arg_uint(args[4], UINT32_MAX, &sequence))
        Py_RETURN_NONE;
    Py_ssize_t size = PyBytes_GET_SIZE(args[2]);
    if (grow_bytes(a, HEADER_BYTES + size) < 0) return NULL;
    Index *x = &a->index[channel];
    if (x->n == 0) { /* first message of the channel since the last take() */
        a->order[a->n_order++] = (uint16_t)channel;
    }
    if (index_append(x, log_time, (uint64_t)(a->base + a->n)) < 0) return NULL;
    unsigned char *p = a->buf + a->n;
    p[0] = OPCODE_MESSAGE;
    put_le(p + 1, (uint64_t)(FIXED_BYTES + size), 8);
    put_le(p + 9, channel, 2);
    put_le(p + 11, sequence, 4);
    put_le(p + 15, log_time, 8);
    put_le(p + 23, publish_time, 8);
    memcpy(p + HEADER_BYTES, PyBytes_AS_STRING(args[2]), (size_t)size);
    a->n += HEADER_BYTES + size;
    if (a->count == 0 || log_time < a->start) a->start = log_time;
    if (a->count == 0 || log_time > a->end) a->end = log_time;
    a->count++;
    return PyBool_FromLong(a->base + a->n > a->limit);
}

static PyObject *acc_take(Accumulator *a, PyObject *Py_UNUSED(ignored)) {
    PyObject *records = NULL, *indexes = NULL, *counts = NULL, *out = NULL;
    records = PyBytes_FromStringAndSize((const char *)a->buf, a->n);
    indexes = PyList_New(a->n_order);
    counts = PyList_New(a->n_order);
    if (records == NULL || indexes == NULL || counts == NULL) goto done;
    for (Py_ssize_t k = 0; k < a->n_order; k++) {
        Index *x = &a->index[a->order[k]];
        PyObject *list = PyList_New(x->n);
        if (list == NULL) goto done;
        PyList_SET_ITEM(indexes, k, Py_BuildValue("(HN)", a->order[k], list));
        if (PyList_GET_ITEM(indexes, k) == NULL) goto done;
        for (Py_ssize_t j = 0; j < x->n; j++) {
            PyObject *pair = Py_BuildValue("(KK)", (unsigned long long)x->t[j],
                                           (unsigned long long)x->offset[j]);
            if (pair == NULL) goto done;
            PyList_SET_ITEM(list, j, pair);
        }
        PyObject *c = Py_BuildValue("(Hn)", a->order[k], x->n);
        if (c == NULL) goto done;
        PyList_SET_ITEM(counts, k, c);
    }
    out = Py_BuildValue("(OnKKOO)", records, a->count, (unsigned long long)a->start,
                        (unsigned long long)a->end, indexes, counts);
    if (out == NULL) goto done;
    for (Py_ssize_t k = 0; k < a->n_order; k++) a->index[a->order[k]].n = 0;
    a->base += a->n;
    a->n = 0;
    a->n_order = 0;
    a->count = 0;
    a->start = a->end = 0;
done:
    Py_XDECREF(records);
    Py_XDECREF(indexes);
    Py_XDECREF(counts);
    return out;
}

static PyObject *acc_rebase(Accumulator *a, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 2 || !PyLong_Check(args[0]) || !PyLong_Check(args[1])) {
        PyErr_SetString(PyExc_TypeError, "rebase(base, limit): two ints");
        return NULL;
    }
    if (a->count != 0) {
        PyErr_SetString(PyExc_RuntimeError, "rebase(): take() the records first");
        return NULL;
    }
    Py_ssize_t base = PyLong_AsSsize_t(args[0]), limit = PyLong_AsSsize_t(args[1]);
    if ((base == -1 || limit == -1) && PyErr_Occurred()) return NULL;
    a->base = base;
    a->limit = limit;
    Py_RETURN_NONE;
}

static PyObject *acc_count(Accumulator *a, void *Py_UNUSED(closure)) {
    return PyLong_FromSsize_t(a->count);
}

static PyObject *acc_new(PyTypeObject *type, PyObject *args, PyObject *kwargs) {
    if (PyTuple_GET_SIZE(args) != 0 || (kwargs != NULL && PyDict_GET_SIZE(kwargs) != 0)) {
        PyErr_SetString(PyExc_TypeError, "Accumulator() takes no arguments");
        return NULL;
    }
    Accumulator *a = (Accumulator *)type->tp_alloc(type, 0);
    if (a == NULL) return NULL;
    a->index = PyMem_Calloc(N_CHANNELS, sizeof(Index));
    a->order = PyMem_Malloc(N_CHANNELS * sizeof(uint16_t));
    if (a->index == NULL || a->order == NULL) {
        Py_DECREF(a);
        return PyErr_NoMemory();
    }
    a->limit = PY_SSIZE_T_MAX;
    return (PyObject *)a;
}

static void acc_dealloc(Accumulator *a) {
    if (a->index != NULL) {
        for (Py_ssize_t k = 0; k < N_CHANNELS; k++) {
            PyMem_Free(a->index[k].t);
            PyMem_Free(a->index[k].offset);
        }
    }
    PyMem_Free(a->index);
    PyMem_Free(a->order);
    PyMem_Free(a->buf);
    PyTypeObject *type = Py_TYPE(a);
    type->tp_free((PyObject *)a);
    Py_DECREF(type);
}

static PyMethodDef acc_methods[] = {
    {"add", (PyCFunction)(void (*)(void))acc_add, METH_FASTCALL,
     "add(channel_id, log_time, data, publish_time, sequence) -> True once the chunk is "
     "full; None for what it does not take."},
    {"take", (PyCFunction)acc_take, METH_NOARGS,
     "take() -> (records, count, start, end, indexes, counts), and empty again."},
    {"rebase", (PyCFunction)(void (*)(void))acc_rebase, METH_FASTCALL,
     "rebase(base, limit): the chunk's bytes so far and the size past which it is full."},
    {NULL, NULL, 0, NULL}};

static PyGetSetDef acc_getset[] = {
    {"count", (getter)acc_count, NULL, "messages accumulated", NULL},
    {NULL, NULL, NULL, NULL, NULL}};

static PyType_Slot acc_slots[] = {
    {Py_tp_new, acc_new},
    {Py_tp_dealloc, acc_dealloc},
    {Py_tp_methods, acc_methods},
    {Py_tp_getset, acc_getset},
    {Py_tp_doc, "The open MCAP chunk's message records, accumulated."},
    {0, NULL}};

static PyType_Spec acc_spec = {"harness.record._mcap_chunk.Accumulator", sizeof(Accumulator),
                               0, Py_TPFLAGS_DEFAULT, acc_slots};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_mcap_chunk",
                                    "The open MCAP chunk's messages, compiled.", -1, NULL};

PyMODINIT_FUNC PyInit__mcap_chunk(void) {
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    PyObject *type = PyType_FromSpec(&acc_spec);
    if (type == NULL || PyModule_AddObject(m, "Accumulator", type) < 0
        || add_constants(m, 0, NULL, NULL) < 0) {
        Py_XDECREF(type);
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
