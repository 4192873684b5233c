/*
 * What every compiled per-tick step shares (the package's _*.c files, built by
 * hatch_build.py): Python's float semantics where C's differ, and the module plumbing. Each
 * extension's SHA-256 covers this header with its own source (harness.compiled), so an edit
 * here makes every build stale.
 */
#ifndef HARNESS_COMPILED_H
#define HARNESS_COMPILED_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>

#ifndef HARNESS_SOURCE_SHA256
#define HARNESS_SOURCE_SHA256 ""
#endif

/* max(a, b) and min(a, b): a unless b compares greater (smaller), NaN included. */
static inline double py_max(double a, double b) { return (b > a) ? b : a; }
static inline double py_min(double a, double b) { return (b < a) ? b : a; }

/* CPython's float_rem: x % y, with the sign of y. */
static inline double py_mod(double vx, double wx) {
    double mod = fmod(vx, wx);
    if (mod) {
        if ((wx < 0) != (mod < 0)) mod += wx;
    } else {
        mod = copysign(0.0, wx);
    }
    return mod;
}

/* harness.geometry.wrap_pi: (x + π) % 2π − π */
static inline double wrap_pi(double x) { return py_mod(x + M_PI, 2.0 * M_PI) - M_PI; }

/* A float argument, as PyFloat_AsDouble reads it (-1 with an exception set on failure). */
static inline int arg_double(PyObject *x, double *out) {
    *out = PyFloat_CheckExact(x) ? PyFloat_AS_DOUBLE(x) : PyFloat_AsDouble(x);
    return (*out == -1.0 && PyErr_Occurred()) ? -1 : 0;
}

/* Floats args[0:n] into out; -1 with an exception set on failure. */
static inline int arg_doubles(PyObject *const *args, Py_ssize_t n, double *out) {
    for (Py_ssize_t k = 0; k < n; k++)
        if (arg_double(args[k], &out[k]) < 0) return -1;
    return 0;
}

/* An array('d') of exactly n doubles (n < 0: any length), writable when asked; -1 with a
   ValueError naming ``what`` otherwise. Release the view after. */
static inline int double_buffer(PyObject *obj, Py_buffer *view, Py_ssize_t n, int writable,
                                const char *what) {
    if (PyObject_GetBuffer(obj, view, PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0)) < 0)
        return -1;
    if (view->itemsize != (Py_ssize_t)sizeof(double) || view->format == NULL
        || strcmp(view->format, "d") || (n >= 0 && view->len != n * (Py_ssize_t)sizeof(double))) {
        if (n >= 0)
            PyErr_Format(PyExc_ValueError, "%s: expected an array('d') of %zd doubles", what, n);
        else
            PyErr_Format(PyExc_ValueError, "%s: expected an array('d')", what);
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

/* A tuple of the n names (the layout a module exports: PARAM_NAMES, ...). */
static inline PyObject *name_tuple(const char *const *list, int n) {
    PyObject *t = PyTuple_New(n);
    if (t == NULL) return NULL;
    for (int k = 0; k < n; k++) {
        PyObject *s = PyUnicode_FromString(list[k]);
        if (s == NULL) {
            Py_DECREF(t);
            return NULL;
        }
        PyTuple_SET_ITEM(t, k, s);
    }
    return t;
}

/* Add SOURCE_SHA256 and each (name, tuple) pair to module m; -1 on failure (m is kept). */
static inline int add_constants(PyObject *m, int n, const char *const *keys, PyObject **values) {
    int failed = PyModule_AddStringConstant(m, "SOURCE_SHA256", HARNESS_SOURCE_SHA256) < 0;
    for (int k = 0; k < n; k++) {
        if (failed || values[k] == NULL || PyModule_AddObject(m, keys[k], values[k]) < 0) {
            failed = 1;
            Py_XDECREF(values[k]);
        }
    }
    return failed ? -1 : 0;
}

/* A new instance of the frozen dataclass ``cls``, made as harness.values.fast_init's
   __init__ makes it: each field in order, through its slot's descriptor (``fields`` holds
   the descriptors) or into a new __dict__ (``fields`` holds the names), nothing else (the
   classes harness.values.compiled_layout accepts). Steals the references to the n values,
   also on failure (a NULL value: the error already set). */
static inline PyObject *new_instance(PyObject *cls, PyObject *fields, PyObject **values,
                                     Py_ssize_t n) {
    PyObject *obj = NULL, *dict = NULL;
    if (!PyType_Check(cls) || !PyTuple_Check(fields) || PyTuple_GET_SIZE(fields) != n) {
        PyErr_SetString(PyExc_TypeError, "new_instance(): a class and its n fields");
        goto done;
    }
    for (Py_ssize_t k = 0; k < n; k++)
        if (values[k] == NULL) goto done;
    PyTypeObject *type = (PyTypeObject *)cls;
    obj = type->tp_alloc(type, 0);
    if (obj == NULL) goto done;
    int by_name = n > 0 && PyUnicode_Check(PyTuple_GET_ITEM(fields, 0));
    if (by_name && (dict = PyDict_New()) == NULL) goto fail;
    for (Py_ssize_t k = 0; k < n; k++) {
        PyObject *f = PyTuple_GET_ITEM(fields, k);
        if (by_name) {
            if (PyDict_SetItem(dict, f, values[k]) < 0) goto fail;
        } else {
            descrsetfunc set = Py_TYPE(f)->tp_descr_set;
            if (set == NULL) {
                PyErr_SetString(PyExc_TypeError, "new_instance(): a field cannot be set");
                goto fail;
            }
            if (set(f, obj, values[k]) < 0) goto fail;
        }
    }
    if (by_name && PyObject_GenericSetDict(obj, dict, NULL) < 0) goto fail;
    goto done;
fail:
    Py_CLEAR(obj);
done:
    Py_XDECREF(dict);
    for (Py_ssize_t k = 0; k < n; k++) Py_XDECREF(values[k]);
    return obj;
}

#endif
