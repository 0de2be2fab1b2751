/*
 * parafoil_am._core: the C library (src/, compiled into this module) for
 * Python, through CPython's and numpy's C APIs.
 *
 * This file is the runtime the wrappers share, written once: arguments by
 * name, operands (an argument as doubles with leading and core dimensions),
 * the broadcasting loop, canopies and terms, the errors, and the panel
 * module's meshes and options. The wrappers themselves, their docstrings and
 * the method table are generated from src/bindings/api.py and the headers
 * (pfam_generated.c, included below).
 *
 * Every function of the core broadcasts as a numpy ufunc does: each argument
 * has a core shape ((), (3,), (3, 3) or (6, 6)) and any leading dimensions;
 * the leading dimensions broadcast together to S, and every result has shape
 * S + its core shape. Element by element the one C function is called on the
 * same doubles, so a batch equals the scalar calls bit for bit. The loop runs
 * without the GIL from PFAM_PY_NOGIL elements on. The first element that the
 * library refuses stops the loop and raises PfamError (parafoil_am/__init__.py)
 * from the pfam_diag the library filled, with the element's index.
 *
 * The panel functions take a mesh as (vertices, faces) arrays or the path of
 * a mesh file (pfam_mesh_read_file) and release the GIL while they work.
 * Built with PFAM_PY_CORE_ONLY, the module has the core's functions only.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <numpy/arrayobject.h>

#include <math.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <parafoil_am/parafoil_am.h>
#ifndef PFAM_PY_CORE_ONLY
#  include <parafoil_am/panel.h>
#endif

#if PY_VERSION_HEX < 0x030A0000
static PyObject *Py_NewRef(PyObject *o)
{
  Py_INCREF(o);
  return o;
}
#endif

/* batches of at least this many elements run without the GIL */
#define PFAM_PY_NOGIL 2048

/* The classes and the error factory of the Python side, set by _setup() */
static PyObject *canopy_type, *terms_type, *panel_result_type, *make_error;

/* ---- errors ------------------------------------------------------------- */

/* Raise PfamError for the diag a failed call filled: make_error(status,
 * function, field, detail, index), field and detail the diag's (None when
 * empty), index a tuple or NULL (None). PfamError's text is
 * pfam_diag_format's line (_diag_format below). Steals nothing. */
static PyObject *raise_diag(const char *function, const pfam_diag *d, PyObject *index)
{
  PyObject *exc;
  if (make_error == NULL) {
    PyErr_Format(PyExc_RuntimeError, "%s failed with status %d", function, (int)d->status);
    return NULL;
  }
  exc = PyObject_CallFunction(make_error, "isNNO", (int)d->status, function,
                              d->field[0] ? PyUnicode_FromString(d->field) : Py_NewRef(Py_None),
                              d->message[0] ? PyUnicode_FromString(d->message) : Py_NewRef(Py_None),
                              index ? index : Py_None);
  if (exc != NULL) {
    PyErr_SetObject((PyObject *)Py_TYPE(exc), exc);
    Py_DECREF(exc);
  }
  return NULL;
}

/* ---- arguments -------------------------------------------------------------- */

/* METH_FASTCALL | METH_KEYWORDS arguments by name: out[i] is borrowed, NULL
 * when not given; the first nreq are required. */
static int parse_args(const char *fname, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                      const char *const *names, int nreq, int nmax, PyObject **out)
{
  Py_ssize_t i, k, nkw;
  for (i = 0; i < nmax; ++i)
    out[i] = NULL;
  if (nargs > nmax) {
    PyErr_Format(PyExc_TypeError, "%s() takes at most %d arguments (%zd given)", fname, nmax,
                 nargs);
    return -1;
  }
  for (i = 0; i < nargs; ++i)
    out[i] = args[i];
  nkw = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
  for (k = 0; k < nkw; ++k) {
    PyObject *key = PyTuple_GET_ITEM(kwnames, k);
    int found = 0;
    for (i = 0; i < nmax; ++i) {
      if (PyUnicode_CompareWithASCIIString(key, names[i]) == 0) {
        if (out[i] != NULL) {
          PyErr_Format(PyExc_TypeError, "%s() got multiple values for argument '%s'", fname,
                       names[i]);
          return -1;
        }
        out[i] = args[nargs + k];
        found = 1;
        break;
      }
    }
    if (!found) {
      PyErr_Format(PyExc_TypeError, "%s() got an unexpected keyword argument '%U'", fname, key);
      return -1;
    }
  }
  for (i = 0; i < nreq; ++i) {
    if (out[i] == NULL) {
      PyErr_Format(PyExc_TypeError, "%s() missing required argument '%s'", fname, names[i]);
      return -1;
    }
  }
  return 0;
}

/* ---- operands: an argument as doubles with leading and core dimensions --------- */

typedef struct operand {
  PyArrayObject *arr; /* owned; NULL when buf holds the value */
  const double *data; /* the first element's core block */
  int nd;             /* leading (loop) dimensions */
  npy_intp shape[NPY_MAXDIMS];
  npy_intp strides[NPY_MAXDIMS]; /* in doubles */
  double buf[9];
} operand;

static void operand_init(operand *op)
{
  op->arr = NULL;
  op->data = NULL;
  op->nd = 0;
}

static void operand_free(operand *op)
{
  Py_CLEAR(op->arr);
}

static int number_of(PyObject *o, double *x)
{
  if (PyFloat_CheckExact(o)) {
    *x = PyFloat_AS_DOUBLE(o);
    return 1;
  }
  if (PyLong_CheckExact(o)) {
    *x = PyLong_AsDouble(o);
    return *x == -1.0 && PyErr_Occurred() ? -1 : 1;
  }
  return 0;
}

static void shape_text(char *buf, size_t len, int nd, const npy_intp *shape)
{
  int k;
  size_t used = 0;
  used += (size_t)snprintf(buf, len, "(");
  for (k = 0; k < nd && used < len; ++k)
    used += (size_t)snprintf(buf + used, len - used, "%s%ld", k ? ", " : "", (long)shape[k]);
  if (used < len)
    snprintf(buf + used, len - used, nd == 1 ? ",)" : ")");
}

/* obj as float64 with core shape (c0[, c1]) (core_nd 0, 1 or 2) after any
 * leading dimensions. Python floats, ints and short tuples or lists of them
 * are read without numpy; anything else goes through numpy with 'safe'
 * casting (ints and bools are accepted, complex numbers and objects are
 * not), copied when not C-contiguous, aligned and native. */
static int get_operand(PyObject *obj, int core_nd, npy_intp c0, npy_intp c1, const char *name,
                       operand *op)
{
  PyArrayObject *a;
  int nd, k;
  operand_init(op);
  if (obj == Py_None) {
    PyErr_Format(PyExc_TypeError, "%s must be a number or an array of numbers, not None", name);
    return -1;
  }
  if (core_nd == 0) {
    int r = number_of(obj, &op->buf[0]);
    if (r < 0)
      return -1;
    if (r > 0) {
      op->data = op->buf;
      return 0;
    }
  } else if (core_nd == 1 && (PyTuple_CheckExact(obj) || PyList_CheckExact(obj)) &&
             PySequence_Fast_GET_SIZE(obj) == c0 && c0 <= 9) {
    PyObject **items = PySequence_Fast_ITEMS(obj);
    npy_intp i;
    for (i = 0; i < c0; ++i) {
      int r = number_of(items[i], &op->buf[i]);
      if (r < 0)
        return -1;
      if (r == 0)
        break;
    }
    if (i == c0) {
      op->data = op->buf;
      return 0;
    }
  }
  if (PyArray_CheckExact(obj) && PyArray_TYPE((PyArrayObject *)obj) == NPY_DOUBLE &&
      PyArray_ISCARRAY_RO((PyArrayObject *)obj) && PyArray_ISNOTSWAPPED((PyArrayObject *)obj)) {
    Py_INCREF(obj);
    a = (PyArrayObject *)obj;
  } else {
    if (PyUnicode_Check(obj) || PyBytes_Check(obj)) {
      PyErr_Format(PyExc_TypeError, "%s must be numbers, not %s", name, Py_TYPE(obj)->tp_name);
      return -1;
    }
    a = (PyArrayObject *)PyArray_FromAny(
        obj, PyArray_DescrFromType(NPY_DOUBLE), 0, 0,
        NPY_ARRAY_CARRAY_RO | NPY_ARRAY_NOTSWAPPED | NPY_ARRAY_ENSUREARRAY, NULL);
    if (a == NULL) {
      if (PyErr_ExceptionMatches(PyExc_TypeError) || PyErr_ExceptionMatches(PyExc_ValueError)) {
        /* say which argument */
        PyObject *type, *value, *tb;
        PyErr_Fetch(&type, &value, &tb);
        PyErr_NormalizeException(&type, &value, &tb);
        PyErr_Format(type, "%s: %S", name, value);
        Py_XDECREF(type);
        Py_XDECREF(value);
        Py_XDECREF(tb);
      }
      return -1;
    }
    if (PyArray_TYPE(a) != NPY_DOUBLE) { /* cannot happen: FromAny gave float64 */
      Py_DECREF(a);
      PyErr_Format(PyExc_TypeError, "%s must be float64", name);
      return -1;
    }
  }
  nd = PyArray_NDIM(a);
  if (nd < core_nd || (core_nd >= 1 && PyArray_DIM(a, nd - core_nd) != c0) ||
      (core_nd == 2 && PyArray_DIM(a, nd - 1) != c1)) {
    char got[160];
    shape_text(got, sizeof got, nd, PyArray_DIMS(a));
    if (core_nd == 1)
      PyErr_Format(PyExc_ValueError, "%s must have shape (..., %ld), not %s", name, (long)c0, got);
    else
      PyErr_Format(PyExc_ValueError, "%s must have shape (..., %ld, %ld), not %s", name, (long)c0,
                   (long)c1, got);
    Py_DECREF(a);
    return -1;
  }
  op->arr = a;
  op->data = (const double *)PyArray_DATA(a);
  op->nd = nd - core_nd;
  for (k = 0; k < op->nd; ++k) {
    op->shape[k] = PyArray_DIM(a, k);
    op->strides[k] = PyArray_STRIDE(a, k) / (npy_intp)sizeof(double);
  }
  return 0;
}

/* ---- the broadcasting loop ---------------------------------------------------- */

#define MAXOPS 16
#define MAXOUT 8

/* What a kernel reads beside its operands: the hstar of each canopy
 * argument, the flags, and the hstar of a canopy result. */
typedef struct pfpy_ctx {
  int hstar[2];
  unsigned flags;
  int out_hstar;
} pfpy_ctx;

/* one element: in[i] points at operand i's core block, out[j] at result j's;
 * returns the C function's pfam_status, diag filled on failure */
typedef int (*kernel_fn)(pfpy_ctx *ctx, const double *const *in, double *const *out,
                         pfam_diag *diag);

typedef struct loop {
  int nin, nout;
  operand *ops;
  const char *const *names; /* of the operands, for messages */
  int out_nd[MAXOUT];       /* core dimensions of each result */
  npy_intp out_core[MAXOUT][2];
  PyObject *out[MAXOUT]; /* results (new references) */
  PyObject *index;       /* the failing element's index, or NULL */
  int status;            /* PFAM_OK, or the failing element's */
  pfam_diag diag;        /* why it failed, as the library said it */
  int nd;                /* broadcast leading dimensions */
  npy_intp shape[NPY_MAXDIMS];
} loop;

static int broadcast(loop *L)
{
  int i, k;
  L->nd = 0;
  for (i = 0; i < L->nin; ++i)
    if (L->ops[i].nd > L->nd)
      L->nd = L->ops[i].nd;
  for (k = 0; k < L->nd; ++k)
    L->shape[k] = 1;
  for (i = 0; i < L->nin; ++i) {
    const operand *op = &L->ops[i];
    for (k = 0; k < op->nd; ++k) {
      const int K = L->nd - op->nd + k;
      const npy_intp d = op->shape[k];
      if (d == 1)
        continue;
      if (L->shape[K] == 1) {
        L->shape[K] = d;
      } else if (L->shape[K] != d) {
        char a[160], b[160];
        int j;
        for (j = 0; j < i; ++j) { /* the earlier operand that set this size */
          const int kk = K - (L->nd - L->ops[j].nd);
          if (kk >= 0 && L->ops[j].shape[kk] != 1)
            break;
        }
        if (j == i)
          j = 0;
        shape_text(a, sizeof a, L->ops[j].nd, L->ops[j].shape);
        shape_text(b, sizeof b, op->nd, op->shape);
        PyErr_Format(PyExc_ValueError,
                     "cannot broadcast the leading dimensions of %s %s and %s %s together",
                     L->names[j], a, L->names[i], b);
        return -1;
      }
    }
  }
  return 0;
}

/* Broadcast the operands, make the results and run kernel on every element.
 * Returns 0 (L->out filled, L->status = PFAM_OK), 1 (an element failed:
 * L->status, L->diag, L->index set, results freed) or -1 (a Python error). */
static int run_loop(loop *L, kernel_fn kernel, pfpy_ctx *ctx)
{
  npy_intp idx[NPY_MAXDIMS], bstr[MAXOPS][NPY_MAXDIMS], n, N = 1, size[MAXOUT];
  const double *in[MAXOPS];
  double *out[MAXOUT];
  int i, j, k, status = PFAM_OK;
  L->index = NULL;
  L->status = PFAM_OK;
  /* an empty diag, items numbered from 0 as Python indexes them (the
   * library fills all of it on a failure and touches none on success) */
  L->diag.index_base = 0;
  L->diag.status = PFAM_OK;
  L->diag.field[0] = L->diag.message[0] = '\0';
  for (j = 0; j < L->nout; ++j)
    L->out[j] = NULL;
  if (broadcast(L) != 0)
    return -1;
  for (k = 0; k < L->nd; ++k)
    N *= L->shape[k];
  for (j = 0; j < L->nout; ++j) {
    npy_intp dims[NPY_MAXDIMS + 2];
    const int cnd = L->out_nd[j];
    for (k = 0; k < L->nd; ++k)
      dims[k] = L->shape[k];
    size[j] = 1;
    for (k = 0; k < cnd; ++k) {
      dims[L->nd + k] = L->out_core[j][k];
      size[j] *= L->out_core[j][k];
    }
    if (L->nd + cnd > NPY_MAXDIMS) {
      PyErr_SetString(PyExc_ValueError, "too many leading dimensions");
      goto fail;
    }
    if (L->nd + cnd == 0) {
      out[j] = NULL; /* a float, made below */
      continue;
    }
    L->out[j] = PyArray_SimpleNew(L->nd + cnd, dims, NPY_DOUBLE);
    if (L->out[j] == NULL)
      goto fail;
    out[j] = (double *)PyArray_DATA((PyArrayObject *)L->out[j]);
  }
  {
    double scalars[MAXOUT];
    for (j = 0; j < L->nout; ++j)
      if (L->out[j] == NULL)
        out[j] = &scalars[j];
    for (i = 0; i < L->nin; ++i) {
      const operand *op = &L->ops[i];
      in[i] = op->data;
      for (k = 0; k < L->nd; ++k) {
        const int kk = k - (L->nd - op->nd);
        bstr[i][k] = kk >= 0 && op->shape[kk] != 1 ? op->strides[kk] : 0;
      }
    }
    for (k = 0; k < L->nd; ++k)
      idx[k] = 0;
    {
      PyThreadState *save = N >= PFAM_PY_NOGIL ? PyEval_SaveThread() : NULL;
      for (n = 0; n < N; ++n) {
        status = kernel(ctx, in, out, &L->diag);
        if (status != PFAM_OK)
          break;
        for (j = 0; j < L->nout; ++j)
          out[j] += size[j];
        for (k = L->nd - 1; k >= 0; --k) {
          if (++idx[k] < L->shape[k]) {
            for (i = 0; i < L->nin; ++i)
              in[i] += bstr[i][k];
            break;
          }
          idx[k] = 0;
          for (i = 0; i < L->nin; ++i)
            in[i] -= bstr[i][k] * (L->shape[k] - 1);
        }
      }
      if (save != NULL)
        PyEval_RestoreThread(save);
    }
    if (status == PFAM_OK) {
      for (j = 0; j < L->nout; ++j) {
        if (L->out[j] == NULL && (L->out[j] = PyFloat_FromDouble(scalars[j])) == NULL)
          goto fail;
      }
      return 0;
    }
  }
  L->status = status;
  if (L->nd > 0) {
    L->index = PyTuple_New(L->nd);
    if (L->index == NULL)
      goto fail;
    for (k = 0; k < L->nd; ++k) {
      PyObject *v = PyLong_FromSsize_t((Py_ssize_t)idx[k]);
      if (v == NULL) {
        Py_CLEAR(L->index);
        goto fail;
      }
      PyTuple_SET_ITEM(L->index, k, v);
    }
  }
  for (j = 0; j < L->nout; ++j)
    Py_CLEAR(L->out[j]);
  return 1;
fail:
  for (j = 0; j < L->nout; ++j)
    Py_CLEAR(L->out[j]);
  return -1;
}

static void free_ops(operand *ops, int n)
{
  int i;
  for (i = 0; i < n; ++i)
    operand_free(&ops[i]);
}

/* ---- canopies and terms --------------------------------------------------------- */

static const char *const canopy_fields[7] = {"span",           "chord", "thickness", "arc_radius",
                                             "arc_half_angle", "k_A",   "k_B"};
/* the members' names as interned strings, and "hstar" (module init) */
static PyObject *canopy_attr[8];

/* hstar from the canopy's string. Anything else is passed on as the value
 * after the last, which the library refuses (PFAM_EINVAL, field "hstar"),
 * so that it says why, as for any member. */
static int hstar_of(PyObject *h)
{
  if (PyUnicode_Check(h)) {
    if (PyUnicode_CompareWithASCIIString(h, "quarter-theta") == 0)
      return PFAM_HSTAR_QUARTER_THETA;
    if (PyUnicode_CompareWithASCIIString(h, "arc") == 0)
      return PFAM_HSTAR_ARC;
  }
  return PFAM_HSTAR_ARC + 1;
}

/* the canopy's seven numbers as operands ops[0..6], named name.member in
 * names[0..6], and its hstar; -1 on a Python error (ops freed) */
static int get_canopy(PyObject *c, const char *pyname, operand *ops, const char **names, int *hstar)
{
  static const char *const full[7] = {
      "canopy.span",           "canopy.chord", "canopy.thickness", "canopy.arc_radius",
      "canopy.arc_half_angle", "canopy.k_A",   "canopy.k_B"};
  int i;
  PyObject *h;
  for (i = 0; i < 7; ++i)
    operand_init(&ops[i]);
  for (i = 0; i < 7; ++i) {
    PyObject *v = PyObject_GetAttr(c, canopy_attr[i]);
    int r;
    if (v == NULL) {
      PyErr_Format(PyExc_TypeError, "%s: expected a Canopy, got %s (no .%s)", pyname,
                   Py_TYPE(c)->tp_name, canopy_fields[i]);
      free_ops(ops, i);
      return -1;
    }
    names[i] = full[i];
    r = get_operand(v, 0, 0, 0, full[i], &ops[i]);
    Py_DECREF(v);
    if (r != 0) {
      free_ops(ops, i);
      return -1;
    }
  }
  h = PyObject_GetAttr(c, canopy_attr[7]);
  if (h == NULL) {
    free_ops(ops, 7);
    return -1;
  }
  *hstar = hstar_of(h);
  Py_DECREF(h);
  return 0;
}

static void pfpy_read_canopy(const double *const *in, int hstar, pfam_canopy *c)
{
  c->span = in[0][0];
  c->chord = in[1][0];
  c->thickness = in[2][0];
  c->arc_radius = in[3][0];
  c->arc_half_angle = in[4][0];
  c->k_A = in[5][0];
  c->k_B = in[6][0];
  c->hstar = (pfam_hstar)hstar;
}

static void pfpy_write_canopy(const pfam_canopy *c, pfpy_ctx *ctx, double *const *out)
{
  *out[0] = c->span;
  *out[1] = c->chord;
  *out[2] = c->thickness;
  *out[3] = c->arc_radius;
  *out[4] = c->arc_half_angle;
  *out[5] = c->k_A;
  *out[6] = c->k_B;
  ctx->out_hstar = (int)c->hstar;
}

/* a Terms-like object's four members as operands ops[0..3] */
static int get_terms(PyObject *t, operand *ops, const char **names)
{
  static const char *const members[4] = {"m", "I", "a_pc", "a_rc"};
  static const char *const full[4] = {"terms.m", "terms.I", "terms.a_pc", "terms.a_rc"};
  int i;
  for (i = 0; i < 4; ++i) {
    PyObject *v;
    int r;
    if (terms_type != NULL && Py_IS_TYPE(t, (PyTypeObject *)terms_type)) {
      v = PyTuple_GET_ITEM(t, i);
      Py_INCREF(v);
    } else {
      v = PyObject_GetAttrString(t, members[i]);
      if (v == NULL) {
        PyErr_Format(PyExc_TypeError, "terms must be a Terms (m, I, a_pc, a_rc), not %s",
                     Py_TYPE(t)->tp_name);
        free_ops(ops, i);
        return -1;
      }
    }
    names[i] = full[i];
    r = get_operand(v, i < 2 ? 1 : 0, 3, 0, full[i], &ops[i]);
    Py_DECREF(v);
    if (r != 0) {
      free_ops(ops, i);
      return -1;
    }
  }
  return 0;
}

static void pfpy_read_terms(const double *const *in, pfam_terms *t)
{
  memcpy(t->m, in[0], sizeof t->m);
  memcpy(t->I, in[1], sizeof t->I);
  t->a_pc = in[2][0];
  t->a_rc = in[3][0];
}

static void pfpy_write_terms(const pfam_terms *t, double *const *out)
{
  memcpy(out[0], t->m, sizeof t->m);
  memcpy(out[1], t->I, sizeof t->I);
  *out[2] = t->a_pc;
  *out[3] = t->a_rc;
}

/* ---- the generated wrappers' one call -------------------------------------------- */

/* the kinds of api.py: of an argument, and of a result */
enum { PFPY_SCALAR, PFPY_VEC3, PFPY_MAT3, PFPY_MAT6, PFPY_CANOPY, PFPY_TERMS, PFPY_FLAGS };

typedef struct pfpy_param {
  int kind;
  const double *dflt; /* the value when left out, or NULL (required; flags: 0) */
} pfpy_param;

typedef struct pfpy_sig {
  const char *py_name, *c_name;
  int nparams, nreq;
  const char *const *names; /* of the parameters */
  const pfpy_param *params;
  int nresults;
  const int *results;
  kernel_fn kernel;
} pfpy_sig;

#define MAXARGS 10

/* A result object from L->out[j..]: one array or float, or a Terms or a
 * Canopy of several; steals L->out[j..] (set to NULL) */
static PyObject *take_result(loop *L, int kind, int *j, const pfpy_ctx *ctx)
{
  PyObject *r;
  int k;
  if (kind == PFPY_TERMS) {
    PyTypeObject *tp = (PyTypeObject *)terms_type;
    if (tp == NULL) {
      PyErr_SetString(PyExc_RuntimeError, "parafoil_am._core: _setup() was not called");
      return NULL;
    }
    r = tp->tp_alloc(tp, 4);
    if (r == NULL)
      return NULL;
    for (k = 0; k < 4; ++k) {
      PyTuple_SET_ITEM(r, k, L->out[*j + k]);
      L->out[*j + k] = NULL;
    }
    *j += 4;
    return r;
  }
  if (kind == PFPY_CANOPY) {
    if (canopy_type == NULL) {
      PyErr_SetString(PyExc_RuntimeError, "parafoil_am._core: _setup() was not called");
      return NULL;
    }
    r = PyObject_CallFunction(canopy_type, "OOOOOOOs", L->out[*j], L->out[*j + 1], L->out[*j + 2],
                              L->out[*j + 3], L->out[*j + 4], L->out[*j + 5], L->out[*j + 6],
                              ctx->out_hstar == PFAM_HSTAR_ARC ? "arc" : "quarter-theta");
    for (k = 0; k < 7; ++k)
      Py_CLEAR(L->out[*j + k]);
    *j += 7;
    return r;
  }
  r = L->out[*j];
  L->out[(*j)++] = NULL;
  return r;
}

/* Call a generated wrapper's C function (s) with the Python arguments:
 * parse them by name, make the operands, broadcast, run, and return the
 * results or raise PfamError from the failing element's diag. */
static PyObject *pfpy_call(const pfpy_sig *s, PyObject *const *args, Py_ssize_t nargs,
                           PyObject *kwnames)
{
  PyObject *a[MAXARGS], *res[MAXOUT], *r = NULL;
  operand ops[MAXOPS];
  const char *names[MAXOPS];
  pfpy_ctx ctx;
  loop L;
  int i, j, nops = 0, ncanopy = 0, rc;
  if (parse_args(s->py_name, args, nargs, kwnames, s->names, s->nreq, s->nparams, a) != 0)
    return NULL;
  ctx.flags = 0u;
  ctx.out_hstar = 0;
  for (i = 0; i < s->nparams; ++i) {
    const pfpy_param *p = &s->params[i];
    switch (p->kind) {
    case PFPY_CANOPY:
      if (get_canopy(a[i], s->py_name, &ops[nops], &names[nops], &ctx.hstar[ncanopy++]) != 0)
        goto fail;
      nops += 7;
      break;
    case PFPY_TERMS:
      if (get_terms(a[i], &ops[nops], &names[nops]) != 0)
        goto fail;
      nops += 4;
      break;
    case PFPY_FLAGS:
      if (a[i] != NULL) {
        const int t = PyObject_IsTrue(a[i]);
        if (t < 0)
          goto fail;
        ctx.flags = t ? PFAM_OMIT_MUNK : 0u;
      }
      break;
    default: {
      const int nd = p->kind == PFPY_SCALAR ? 0 : p->kind == PFPY_VEC3 ? 1 : 2;
      const npy_intp c = p->kind == PFPY_MAT6 ? 6 : 3;
      names[nops] = s->names[i];
      if (a[i] == NULL) { /* its default: one value, copied */
        operand *op = &ops[nops];
        operand_init(op);
        memcpy(op->buf, p->dflt, (nd == 0 ? 1 : 3) * sizeof *op->buf);
        op->data = op->buf;
      } else if (get_operand(a[i], nd, c, c, s->names[i], &ops[nops]) != 0) {
        goto fail;
      }
      ++nops;
    }
    }
  }
  L.nin = nops;
  L.ops = ops;
  L.names = names;
  L.nout = 0;
  for (i = 0; i < s->nresults; ++i) {
    const int k = s->results[i];
    const int n = k == PFPY_TERMS ? 4 : k == PFPY_CANOPY ? 7 : 1;
    for (j = 0; j < n; ++j) {
      const int nd = k == PFPY_TERMS  ? (j < 2 ? 1 : 0)
                     : k == PFPY_VEC3 ? 1
                     : k == PFPY_MAT6 ? 2
                                      : 0;
      const npy_intp c = k == PFPY_MAT6 ? 6 : 3;
      L.out_nd[L.nout] = nd;
      L.out_core[L.nout][0] = c;
      L.out_core[L.nout][1] = c;
      ++L.nout;
    }
  }
  rc = run_loop(&L, s->kernel, &ctx);
  free_ops(ops, nops);
  if (rc < 0)
    return NULL;
  if (rc > 0) {
    raise_diag(s->c_name, &L.diag, L.index);
    Py_XDECREF(L.index);
    return NULL;
  }
  for (i = 0, j = 0; i < s->nresults; ++i) {
    res[i] = take_result(&L, s->results[i], &j, &ctx);
    if (res[i] == NULL) {
      while (i > 0)
        Py_DECREF(res[--i]);
      for (j = 0; j < L.nout; ++j)
        Py_CLEAR(L.out[j]);
      return NULL;
    }
  }
  if (s->nresults == 1)
    return res[0];
  r = PyTuple_New(s->nresults);
  if (r == NULL) {
    for (i = 0; i < s->nresults; ++i)
      Py_DECREF(res[i]);
    return NULL;
  }
  for (i = 0; i < s->nresults; ++i)
    PyTuple_SET_ITEM(r, i, res[i]);
  return r;
fail:
  free_ops(ops, nops);
  return NULL;
}

#ifndef PFAM_PY_CORE_ONLY
/* ---- meshes ----------------------------------------------------------------------- */

/* A mesh that either borrows numpy arrays (faces copied as int32, with -1
 * in the 4th column of a triangle) or was made by the library */
typedef struct mesh_arg {
  pfam_mesh m;
  PyArrayObject *v, *f; /* owned, or NULL */
  int library;          /* m is the library's: pfam_mesh_free() */
} mesh_arg;

static void mesh_arg_free(mesh_arg *a)
{
  Py_CLEAR(a->v);
  Py_CLEAR(a->f);
  if (a->library)
    pfam_mesh_free(&a->m);
  a->library = 0;
}

static int is_path(PyObject *o)
{
  return PyUnicode_Check(o) || PyBytes_Check(o) || PyObject_HasAttrString(o, "__fspath__");
}

/* The mesh file at path, by its content, coordinates times scale; a
 * refusal is raised as the C function's named (the one the caller binds) */
static int read_file(PyObject *path, double scale, const char *function, pfam_mesh *m)
{
  PyThreadState *save;
  PyObject *bytes = NULL;
  pfam_mesh_read_options opt;
  pfam_diag d;
  int s;
  memset(&d, 0, sizeof d);
  if (!PyUnicode_FSConverter(path, &bytes))
    return -1;
  s = pfam_mesh_read_options_init(&opt, sizeof opt, &d);
  if (s == PFAM_OK) {
    opt.scale = scale;
    save = PyEval_SaveThread();
    s = pfam_mesh_read_file(PyBytes_AS_STRING(bytes), &opt, m, NULL, &d);
    PyEval_RestoreThread(save);
  }
  Py_DECREF(bytes);
  if (s != PFAM_OK) {
    raise_diag(function, &d, NULL);
    return -1;
  }
  return 0;
}

/* (vertices, faces) arrays, or a path when faces is NULL or None (read for
 * the C function named) */
static int get_mesh(PyObject *vertices, PyObject *faces, const char *pyname, const char *function,
                    mesh_arg *out)
{
  PyArrayObject *v, *f, *f4;
  PyArray_Descr *kind;
  npy_intp nf, ncol, i, k;
  memset(out, 0, sizeof *out);
  if ((faces == NULL || faces == Py_None) && is_path(vertices)) {
    if (read_file(vertices, 1.0, function, &out->m) != 0)
      return -1;
    out->library = 1;
    return 0;
  }
  if (faces == NULL || faces == Py_None) {
    PyErr_Format(PyExc_TypeError, "%s: give (vertices, faces) or the path of a mesh file", pyname);
    return -1;
  }
  if (PyUnicode_Check(vertices) || PyBytes_Check(vertices)) {
    PyErr_SetString(PyExc_TypeError, "vertices must be an array of numbers, not a string");
    return -1;
  }
  v = (PyArrayObject *)PyArray_FromAny(vertices, PyArray_DescrFromType(NPY_DOUBLE), 2, 2,
                                       NPY_ARRAY_CARRAY_RO | NPY_ARRAY_NOTSWAPPED, NULL);
  if (v == NULL)
    return -1;
  if (PyArray_DIM(v, 1) != 3) {
    PyErr_Format(PyExc_ValueError, "vertices must have shape (V, 3), not (%ld, %ld)",
                 (long)PyArray_DIM(v, 0), (long)PyArray_DIM(v, 1));
    Py_DECREF(v);
    return -1;
  }
  out->v = v;
  /* faces: integers only (a float index is a mistake, not a cast) */
  f = (PyArrayObject *)PyArray_FromAny(faces, NULL, 0, 0, 0, NULL);
  if (f == NULL)
    goto fail;
  kind = PyArray_DESCR(f);
  if (!PyTypeNum_ISINTEGER(kind->type_num) && !(PyArray_SIZE(f) == 0)) {
    PyErr_Format(PyExc_TypeError, "faces must be integers, not %S", (PyObject *)kind);
    Py_DECREF(f);
    goto fail;
  }
  if (PyArray_NDIM(f) != 2 || (PyArray_DIM(f, 1) != 3 && PyArray_DIM(f, 1) != 4)) {
    char got[160];
    shape_text(got, sizeof got, PyArray_NDIM(f), PyArray_DIMS(f));
    PyErr_Format(PyExc_ValueError, "faces must have shape (F, 3) or (F, 4), not %s", got);
    Py_DECREF(f);
    goto fail;
  }
  nf = PyArray_DIM(f, 0);
  ncol = PyArray_DIM(f, 1);
  {
    npy_intp dims[2];
    PyArrayObject *fl =
        (PyArrayObject *)PyArray_FromAny((PyObject *)f, PyArray_DescrFromType(NPY_INT64), 2, 2,
                                         NPY_ARRAY_CARRAY_RO | NPY_ARRAY_FORCECAST, NULL);
    Py_DECREF(f);
    if (fl == NULL)
      goto fail;
    dims[0] = nf;
    dims[1] = 4;
    f4 = (PyArrayObject *)PyArray_SimpleNew(2, dims, NPY_INT32);
    if (f4 == NULL) {
      Py_DECREF(fl);
      goto fail;
    }
    for (i = 0; i < nf; ++i) {
      const int64_t *src = (const int64_t *)PyArray_GETPTR2(fl, i, 0);
      int32_t *dst = (int32_t *)PyArray_GETPTR2(f4, i, 0);
      for (k = 0; k < 4; ++k) {
        const int64_t x = k < ncol ? src[k] : -1;
        if (k < 3 && x < 0) {
          PyErr_Format(PyExc_ValueError,
                       "faces[%ld, %ld] = %lld: vertex indices are 0-based and >= 0 (a "
                       "negative 4th index marks a triangle)",
                       (long)i, (long)k, (long long)x);
          Py_DECREF(fl);
          Py_DECREF(f4);
          goto fail;
        }
        if (x > INT32_MAX) { /* the library's faces are 32 bits */
          PyErr_Format(PyExc_ValueError, "faces[%ld, %ld] = %lld does not fit 32 bits", (long)i,
                       (long)k, (long long)x);
          Py_DECREF(fl);
          Py_DECREF(f4);
          goto fail;
        }
        dst[k] = x < 0 ? -1 : (int32_t)x;
      }
    }
    Py_DECREF(fl);
  }
  out->f = f4;
  out->m.nv = (size_t)PyArray_DIM(v, 0);
  out->m.nf = (size_t)nf;
  out->m.v = (double(*)[3])PyArray_DATA(v);
  out->m.f = (int32_t(*)[4])PyArray_DATA(f4);
  return 0;
fail:
  mesh_arg_free(out);
  return -1;
}

/* (vertices (V, 3) float64, faces (F, 4) int64, -1 in the 4th column of a
 * triangle; (F, 3) when every face is a triangle) of a library mesh */
static PyObject *mesh_to_arrays(const pfam_mesh *m)
{
  npy_intp dv[2], df[2];
  PyObject *v, *f;
  size_t i;
  int quads = 0;
  for (i = 0; i < m->nf; ++i)
    if (m->f[i][3] >= 0)
      quads = 1;
  dv[0] = (npy_intp)m->nv;
  dv[1] = 3;
  df[0] = (npy_intp)m->nf;
  df[1] = quads ? 4 : 3;
  v = PyArray_SimpleNew(2, dv, NPY_DOUBLE);
  f = PyArray_SimpleNew(2, df, NPY_INT64);
  if (v == NULL || f == NULL) {
    Py_XDECREF(v);
    Py_XDECREF(f);
    return NULL;
  }
  if (m->nv > 0)
    memcpy(PyArray_DATA((PyArrayObject *)v), m->v, m->nv * sizeof *m->v);
  for (i = 0; i < m->nf; ++i) {
    int64_t *dst = (int64_t *)PyArray_GETPTR2((PyArrayObject *)f, (npy_intp)i, 0);
    dst[0] = m->f[i][0];
    dst[1] = m->f[i][1];
    dst[2] = m->f[i][2];
    if (quads)
      dst[3] = m->f[i][3] >= 0 ? m->f[i][3] : -1;
  }
  return Py_BuildValue("(NN)", v, f);
}

/* an optional number (a float, an int or a numpy number; not a bool): 0
 * when absent or None, 1 when read, -1 with an exception */
static int optional_number(PyObject *o, const char *name, double *out)
{
  double x;
  if (o == NULL || o == Py_None)
    return 0;
  if (PyBool_Check(o) || PyComplex_Check(o) || PyArray_IsScalar(o, ComplexFloating) ||
      !(PyFloat_Check(o) || PyLong_Check(o) || PyArray_IsScalar(o, Number))) {
    PyErr_Format(PyExc_TypeError, "%s must be a number, not %s", name, Py_TYPE(o)->tp_name);
    return -1;
  }
  x = PyFloat_AsDouble(o);
  if (x == -1.0 && PyErr_Occurred())
    return -1;
  *out = x;
  return 1;
}

/* an optional int in [lo, hi]: 0 when absent or None, 1 when read, -1 with
 * an exception */
static int int_arg(PyObject *o, const char *name, long lo, long hi, long *out)
{
  long x;
  if (o == NULL || o == Py_None)
    return 0;
  if (!PyLong_Check(o) || PyBool_Check(o)) {
    PyErr_Format(PyExc_TypeError, "%s must be an int, not %s", name, Py_TYPE(o)->tp_name);
    return -1;
  }
  x = PyLong_AsLong(o);
  if (x == -1 && PyErr_Occurred())
    return -1;
  if (x < lo || x > hi) {
    PyErr_Format(PyExc_ValueError, "%s must be from %ld to %ld, not %ld", name, lo, hi, x);
    return -1;
  }
  *out = x;
  return 1;
}

static PyObject *py_read_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                              PyObject *kwnames)
{
  static const char *const names[] = {"path", "unit", "scale"};
  PyObject *a[3], *r;
  pfam_mesh m;
  double scale = 1.0;
  int k;
  (void)self;
  if (parse_args("read_mesh", args, nargs, kwnames, names, 1, 3, a) != 0)
    return NULL;
  if (a[1] != NULL && a[1] != Py_None) {
    pfam_diag d;
    const char *unit;
    memset(&d, 0, sizeof d);
    if (a[2] != NULL && a[2] != Py_None) {
      PyErr_SetString(PyExc_TypeError, "read_mesh: give unit or scale, not both");
      return NULL;
    }
    if (!PyUnicode_Check(a[1])) {
      PyErr_Format(PyExc_TypeError, "unit must be a str, not %s", Py_TYPE(a[1])->tp_name);
      return NULL;
    }
    if ((unit = PyUnicode_AsUTF8(a[1])) == NULL)
      return NULL;
    if (pfam_length_unit(unit, &scale, &d) != PFAM_OK)
      return raise_diag("pfam_length_unit", &d, NULL);
  }
  if ((k = optional_number(a[2], "scale", &scale)) < 0)
    return NULL;
  memset(&m, 0, sizeof m);
  if (read_file(a[0], scale, "pfam_mesh_read_file", &m) != 0)
    return NULL;
  r = mesh_to_arrays(&m);
  pfam_mesh_free(&m);
  return r;
}

static PyObject *py_write_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                               PyObject *kwnames)
{
  PyThreadState *save;
  static const char *const names[] = {"path", "vertices", "faces"};
  PyObject *a[3], *bytes = NULL;
  mesh_arg mesh;
  pfam_diag d;
  int s;
  (void)self;
  if (parse_args("write_mesh", args, nargs, kwnames, names, 3, 3, a) != 0)
    return NULL;
  if (get_mesh(a[1], a[2], "write_mesh", "pfam_mesh_write_file", &mesh) != 0)
    return NULL;
  if (!PyUnicode_FSConverter(a[0], &bytes)) {
    mesh_arg_free(&mesh);
    return NULL;
  }
  memset(&d, 0, sizeof d);
  save = PyEval_SaveThread();
  s = pfam_mesh_write_file(&mesh.m, PyBytes_AS_STRING(bytes), PFAM_MESH_AUTO, &d);
  PyEval_RestoreThread(save);
  Py_DECREF(bytes);
  mesh_arg_free(&mesh);
  if (s != PFAM_OK)
    return raise_diag("pfam_mesh_write_file", &d, NULL);
  return Py_NewRef(Py_None);
}

static PyObject *py_check_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                               PyObject *kwnames)
{
  PyThreadState *save;
  static const char *const names[] = {"vertices", "faces"};
  PyObject *a[2];
  mesh_arg mesh;
  pfam_diag d;
  int s;
  (void)self;
  if (parse_args("check_mesh", args, nargs, kwnames, names, 1, 2, a) != 0)
    return NULL;
  if (get_mesh(a[0], a[1], "check_mesh", "pfam_mesh_check", &mesh) != 0)
    return NULL;
  memset(&d, 0, sizeof d); /* faces numbered from 0, as the arrays index them */
  save = PyEval_SaveThread();
  s = pfam_mesh_check(&mesh.m, &d);
  PyEval_RestoreThread(save);
  mesh_arg_free(&mesh);
  if (s != PFAM_OK)
    return raise_diag("pfam_mesh_check", &d, NULL);
  return Py_NewRef(Py_None);
}

/* one canopy (every member a plain number) */
static int scalar_canopy(PyObject *c, const char *pyname, pfam_canopy *out)
{
  operand ops[7];
  const char *names[7];
  int hstar, i;
  if (get_canopy(c, pyname, ops, names, &hstar) != 0)
    return -1;
  for (i = 0; i < 7; ++i) {
    if (ops[i].nd != 0) {
      PyErr_Format(PyExc_ValueError, "%s takes one canopy: canopy.%s is an array", pyname,
                   canopy_fields[i]);
      free_ops(ops, 7);
      return -1;
    }
  }
  {
    const double *in[7];
    for (i = 0; i < 7; ++i)
      in[i] = ops[i].data;
    pfpy_read_canopy(in, hstar, out);
  }
  free_ops(ops, 7);
  return 0;
}

/* The section of canopy_mesh(): the name as pfam-panel takes it
 * (pfam_section_parse), camber and camber_position over its own; a naca4
 * name's thickness digits must be the canopy's t/c within 0.005 (the canopy
 * gives t, as pfam-panel's --thickness does). Returns 0, or -1 with an
 * exception. */
static int section_arg(PyObject *spec, PyObject *camber, PyObject *position, const pfam_canopy *c,
                       pfam_section *out)
{
  pfam_section sec = pfam_section_ellipse();
  double tr = 0.0, x = 0.0;
  int k;
  if (spec != NULL && spec != Py_None) {
    const char *name;
    pfam_diag d;
    if (!PyUnicode_Check(spec)) {
      PyErr_Format(PyExc_TypeError, "section must be a str, not %s", Py_TYPE(spec)->tp_name);
      return -1;
    }
    name = PyUnicode_AsUTF8(spec);
    if (name == NULL)
      return -1;
    memset(&d, 0, sizeof d);
    if (pfam_section_parse(name, &sec, &tr, &d) != PFAM_OK) {
      raise_diag("pfam_section_parse", &d, NULL);
      return -1;
    }
  }
  if ((k = optional_number(camber, "camber", &x)) < 0)
    return -1;
  if (k > 0)
    sec.camber = x;
  if ((k = optional_number(position, "camber_position", &x)) < 0)
    return -1;
  if (k > 0) {
    if (sec.kind == PFAM_SECTION_CLARKY) {
      PyErr_SetString(PyExc_ValueError, "camber_position goes with the NACA mean line (the "
                                        "'ellipse' and 'naca4' sections): the Clark Y has its own");
      return -1;
    }
    sec.camber_position = x;
  }
  if (sec.kind == PFAM_SECTION_NACA4 && fabs(tr - c->thickness / c->chord) > 0.005) {
    char have[32], want[32]; /* PyErr_Format has no %g */
    snprintf(have, sizeof have, "%g%%", 100.0 * tr);
    snprintf(want, sizeof want, "%g%%", 100.0 * c->thickness / c->chord);
    PyErr_Format(PyExc_ValueError,
                 "section %R is %s thick, but the canopy's t/c is %s: give digits that match", spec,
                 have, want);
    return -1;
  }
  *out = sec;
  return 0;
}

/* a count option: an int >= 0 (the library checks its range) */
static int count_arg(PyObject *o, const char *name, size_t *out)
{
  long x = 0;
  const int k = int_arg(o, name, 0, LONG_MAX, &x);
  if (k > 0)
    *out = (size_t)x;
  return k;
}

static PyObject *py_canopy_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                PyObject *kwnames)
{
  PyThreadState *save;
  static const char *const names[] = {"canopy", "panels",  "n_around", "n_span",
                                      "n_tip",  "section", "camber",   "camber_position"};
  PyObject *a[8], *r;
  pfam_canopy c;
  pfam_canopy_mesh_options opt;
  pfam_mesh m;
  pfam_diag d;
  long panels = 1920;
  int s, k, given = 0;
  (void)self;
  if (parse_args("canopy_mesh", args, nargs, kwnames, names, 1, 8, a) != 0)
    return NULL;
  if (scalar_canopy(a[0], "canopy_mesh", &c) != 0)
    return NULL;
  memset(&d, 0, sizeof d);
  if (pfam_canopy_mesh_options_init(&opt, sizeof opt, &d) != PFAM_OK)
    return raise_diag("pfam_canopy_mesh_options_init", &d, NULL);
  if (section_arg(a[5], a[6], a[7], &c, &opt.section) != 0)
    return NULL;
  if (int_arg(a[1], "panels", 16, 20000000, &panels) < 0)
    return NULL;
  /* the counts that the panel count gives (mesh_shapes.h: n_around = n_span =
   * 2 round(sqrt(panels / 1.2) / 2), at least 8, n_tip = n_around / 10, at
   * least 1), each given one in their place */
  {
    size_t na = (size_t)(2.0 * floor(0.5 * sqrt((double)panels / 1.2) + 0.5));
    if (na < 8)
      na = 8;
    opt.n_around = na;
    opt.n_span = na;
    opt.n_tip = na / 10 > 0 ? na / 10 : 1;
  }
  for (k = 0; k < 3; ++k) {
    size_t *dst = k == 0 ? &opt.n_around : k == 1 ? &opt.n_span : &opt.n_tip;
    const int got = count_arg(a[2 + k], names[2 + k], dst);
    if (got < 0)
      return NULL;
    given |= got;
  }
  opt.panels = given ? 0 : (size_t)panels;
  memset(&m, 0, sizeof m);
  save = PyEval_SaveThread();
  s = pfam_mesh_canopy(&c, &opt, &m, &d);
  PyEval_RestoreThread(save);
  if (s != PFAM_OK)
    return raise_diag("pfam_mesh_canopy", &d, NULL);
  r = mesh_to_arrays(&m);
  pfam_mesh_free(&m);
  return r;
}

/* a 3-vector argument that must be one point */
static int point_arg(PyObject *o, const char *name, double out[3])
{
  operand op;
  if (o == NULL)
    return 0;
  if (get_operand(o, 1, 3, 0, name, &op) != 0)
    return -1;
  if (op.nd != 0) {
    operand_free(&op);
    PyErr_Format(PyExc_ValueError, "%s must be one point, shape (3,)", name);
    return -1;
  }
  memcpy(out, op.data, 3 * sizeof *out);
  operand_free(&op);
  return 0;
}

static PyObject *py_ellipsoid_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                   PyObject *kwnames)
{
  static const char *const names[] = {"semi_axes", "polar_axis", "n_around", "n_along"};
  PyObject *a[4], *r;
  double ax[3];
  pfam_mesh m;
  pfam_diag d;
  long polar = 0;
  size_t na = 32, nl = 16;
  int s;
  (void)self;
  if (parse_args("ellipsoid_mesh", args, nargs, kwnames, names, 1, 4, a) != 0)
    return NULL;
  if (int_arg(a[1], "polar_axis", INT_MIN, INT_MAX, &polar) < 0 ||
      count_arg(a[2], "n_around", &na) < 0 || count_arg(a[3], "n_along", &nl) < 0)
    return NULL;
  if (point_arg(a[0], "semi_axes", ax) != 0)
    return NULL;
  memset(&m, 0, sizeof m);
  memset(&d, 0, sizeof d);
  s = pfam_mesh_ellipsoid(ax, (int)polar, na, nl, &m, &d);
  if (s != PFAM_OK)
    return raise_diag("pfam_mesh_ellipsoid", &d, NULL);
  r = mesh_to_arrays(&m);
  pfam_mesh_free(&m);
  return r;
}

static int float_arg(PyObject *o, const char *name, double *out)
{
  if (o == NULL)
    return 0;
  if (PyBool_Check(o) || !(PyFloat_Check(o) || PyLong_Check(o) || PyArray_IsScalar(o, Number))) {
    PyErr_Format(PyExc_TypeError, "%s must be a number, not %s", name, Py_TYPE(o)->tp_name);
    return -1;
  }
  *out = PyFloat_AsDouble(o);
  return *out == -1.0 && PyErr_Occurred() ? -1 : 0;
}

static PyObject *py_mesh_air_matrix(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                    PyObject *kwnames)
{
  PyThreadState *save;
  static const char *const names[] = {"vertices", "faces", "rho", "o"};
  PyObject *a[4];
  mesh_arg mesh;
  double rho = 1.0, o[3] = {0.0, 0.0, 0.0};
  pfam_diag d;
  npy_intp dims[2] = {6, 6};
  PyObject *A;
  int s;
  (void)self;
  if (parse_args("mesh_air_matrix", args, nargs, kwnames, names, 1, 4, a) != 0)
    return NULL;
  if (float_arg(a[2], "rho", &rho) != 0 || point_arg(a[3], "o", o) != 0)
    return NULL;
  if (get_mesh(a[0], a[1], "mesh_air_matrix", "pfam_mesh_air_matrix", &mesh) != 0)
    return NULL;
  A = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
  if (A == NULL) {
    mesh_arg_free(&mesh);
    return NULL;
  }
  memset(&d, 0, sizeof d);
  save = PyEval_SaveThread();
  s = pfam_mesh_air_matrix(&mesh.m, rho, o, (pfam_mat6 *)PyArray_DATA((PyArrayObject *)A), &d);
  PyEval_RestoreThread(save);
  mesh_arg_free(&mesh);
  if (s != PFAM_OK) {
    Py_DECREF(A);
    return raise_diag("pfam_mesh_air_matrix", &d, NULL);
  }
  return A;
}

/* the progress callback: a Python callable, called with the GIL; its first
 * exception is kept and raised when the solve returns */
typedef struct progress_ctx {
  PyObject *fn;
  PyObject *error; /* (type, value, traceback) or NULL */
} progress_ctx;

static void on_progress(void *vctx, const char *stage, double fraction)
{
  progress_ctx *p = (progress_ctx *)vctx;
  PyGILState_STATE g = PyGILState_Ensure();
  if (p->error == NULL) {
    PyObject *r = PyObject_CallFunction(p->fn, "sd", stage, fraction);
    if (r == NULL) {
      PyObject *t, *v, *tb;
      PyErr_Fetch(&t, &v, &tb);
      p->error = Py_BuildValue("(OOO)", t ? t : Py_None, v ? v : Py_None, tb ? tb : Py_None);
      Py_XDECREF(t);
      Py_XDECREF(v);
      Py_XDECREF(tb);
      PyErr_Clear();
    } else {
      Py_DECREF(r);
    }
  }
  PyGILState_Release(g);
}

/* the index of o among the names, -1 when o is absent or None, -2 with
 * ValueError when it is none of them */
static int choice(PyObject *o, const char *what, const char *const *names, int n, const char *said)
{
  int k;
  if (o == NULL || o == Py_None)
    return -1;
  for (k = 0; k < n && PyUnicode_Check(o); ++k)
    if (PyUnicode_CompareWithASCIIString(o, names[k]) == 0)
      return k;
  PyErr_Format(PyExc_ValueError, "%s must be %s, not %R", what, said, o);
  return -2;
}

static const char *engine_name(pfam_panel_engine e)
{
  return e == PFAM_ENGINE_FAST ? "fast" : e == PFAM_ENGINE_DENSE_LU ? "dense-lu" : "dense-gmres";
}

/* engine=, or method= and solver=, onto pfam_panel_engine: 0, or -1 with
 * ValueError, or 1 with the refusal in d */
static int engine_arg(PyObject *engine, PyObject *method, PyObject *solver, pfam_panel_engine *out,
                      pfam_diag *d)
{
  static const char *const engines[] = {"auto", "dense-gmres", "dense-lu", "fast"};
  static const char *const methods[] = {"auto", "dense", "fast"};
  static const char *const solvers[] = {"gmres", "lu"};
  const int e = choice(engine, "engine", engines, 4, "'auto', 'dense-gmres', 'dense-lu' or 'fast'");
  const int m = choice(method, "method", methods, 3, "'auto', 'dense' or 'fast'");
  const int s = choice(solver, "solver", solvers, 2, "'gmres' or 'lu'");
  if (e == -2 || m == -2 || s == -2)
    return -1;
  if (e >= 0) {
    if (m >= 0 || s >= 0) {
      PyErr_SetString(PyExc_ValueError, "give engine, or method and solver, not both");
      return -1;
    }
    *out = e == 0   ? PFAM_ENGINE_AUTO
           : e == 1 ? PFAM_ENGINE_DENSE_GMRES
           : e == 2 ? PFAM_ENGINE_DENSE_LU
                    : PFAM_ENGINE_FAST;
    return 0;
  }
  if (m == 2) { /* fast: GMRES over the operator, the only solver it has */
    if (s == 1) {
      pfam_diag_fail(d, PFAM_EINVAL, "solver",
                     "solver 'lu' does not go with method 'fast', which solves by GMRES");
      return 1;
    }
    *out = PFAM_ENGINE_FAST;
  } else if (m == 1 || s >= 0) {
    *out = s == 1 ? PFAM_ENGINE_DENSE_LU : PFAM_ENGINE_DENSE_GMRES;
  } else {
    *out = PFAM_ENGINE_AUTO;
  }
  return 0;
}

static PyObject *py_panel_solve(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                PyObject *kwnames)
{
  PyThreadState *save;
  static const char *const names[] = {
      "vertices", "faces",           "ref",       "density",        "symmetry",
      "solver",   "exact_diameters", "tolerance", "max_iterations", "progress",
      "method",   "far_tolerance",   "threads",   "engine"};
  PyObject *a[14], *A, *r;
  mesh_arg mesh;
  pfam_panel_options opt;
  pfam_panel_result res;
  pfam_diag d;
  progress_ctx prog = {NULL, NULL};
  double ref[3] = {0.0, 0.0, 0.0}, rho = 1.0;
  long maxit, threads;
  npy_intp dims[2] = {6, 6};
  int s;
  (void)self;
  if (parse_args("panel_solve", args, nargs, kwnames, names, 1, 14, a) != 0)
    return NULL;
  memset(&d, 0, sizeof d); /* faces numbered from 0, as the arrays index them */
  if (pfam_panel_options_init(&opt, sizeof opt, &d) != PFAM_OK ||
      pfam_panel_result_init(&res, sizeof res, &d) != PFAM_OK)
    return raise_diag("pfam_panel_options_init", &d, NULL);
  maxit = opt.max_iterations;
  threads = opt.threads;
  if (point_arg(a[2], "ref", ref) != 0 || float_arg(a[3], "density", &rho) != 0 ||
      float_arg(a[6], "exact_diameters", &opt.exact_diameters) != 0 ||
      float_arg(a[7], "tolerance", &opt.tolerance) != 0 ||
      float_arg(a[11], "far_tolerance", &opt.far_tolerance) != 0)
    return NULL;
  switch (engine_arg(a[13], a[10], a[5], &opt.engine, &d)) {
  case 0: break;
  case 1: return raise_diag("pfam_panel_solve", &d, NULL);
  default: return NULL;
  }
  if (int_arg(a[12], "threads", 0, 1024, &threads) < 0 ||
      int_arg(a[8], "max_iterations", 1, 1000000, &maxit) < 0)
    return NULL;
  opt.threads = (int)threads;
  opt.max_iterations = (int)maxit;
  if (a[4] != NULL) {
    const int t = PyObject_IsTrue(a[4]);
    if (t < 0)
      return NULL;
    opt.symmetry = t;
  }
  if (a[9] != NULL && a[9] != Py_None) {
    if (!PyCallable_Check(a[9])) {
      PyErr_SetString(PyExc_TypeError, "progress must be callable: progress(stage, fraction)");
      return NULL;
    }
    prog.fn = a[9];
    opt.progress = on_progress;
    opt.progress_ctx = &prog;
  }
  if (get_mesh(a[0], a[1], "panel_solve", "pfam_panel_solve", &mesh) != 0)
    return NULL;
  save = PyEval_SaveThread();
  s = pfam_panel_solve(&mesh.m, ref, rho, &opt, &res, &d);
  PyEval_RestoreThread(save);
  mesh_arg_free(&mesh);
  if (prog.error != NULL) {
    PyErr_Restore(
        Py_NewRef(PyTuple_GET_ITEM(prog.error, 0)), Py_NewRef(PyTuple_GET_ITEM(prog.error, 1)),
        PyTuple_GET_ITEM(prog.error, 2) == Py_None ? NULL
                                                   : Py_NewRef(PyTuple_GET_ITEM(prog.error, 2)));
    Py_DECREF(prog.error);
    return NULL;
  }
  if (s != PFAM_OK)
    return raise_diag("pfam_panel_solve", &d, NULL);
  A = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
  if (A == NULL)
    return NULL;
  memcpy(PyArray_DATA((PyArrayObject *)A), &res.A, sizeof res.A);
  if (panel_result_type == NULL) {
    Py_DECREF(A);
    PyErr_SetString(PyExc_RuntimeError, "parafoil_am._core: _setup() was not called");
    return NULL;
  }
  r = PyObject_CallFunction(
      panel_result_type,
      "Ndnnindddds"
      "s",
      A, res.asymmetry, (Py_ssize_t)res.panels, (Py_ssize_t)res.unknowns, res.iterations,
      (Py_ssize_t)res.bytes, res.seconds_assembly, res.seconds_solve, res.seconds, res.size_ratio,
      res.engine == PFAM_ENGINE_FAST ? "fast" : "dense", engine_name(res.engine));
  return r;
}

static PyObject *py_panel_richardson(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                     PyObject *kwnames)
{
  static const char *const names[] = {"A1", "n1", "A2", "n2", "p"};
  PyObject *a[5], *A;
  operand A1, A2;
  double n1 = 0.0, n2 = 0.0, p = 1.0;
  npy_intp dims[2] = {6, 6};
  pfam_diag d;
  int s;
  (void)self;
  if (parse_args("panel_richardson", args, nargs, kwnames, names, 4, 5, a) != 0)
    return NULL;
  if (float_arg(a[1], "n1", &n1) != 0 || float_arg(a[3], "n2", &n2) != 0 ||
      float_arg(a[4], "p", &p) != 0)
    return NULL;
  if (get_operand(a[0], 2, 6, 6, "A1", &A1) != 0)
    return NULL;
  if (get_operand(a[2], 2, 6, 6, "A2", &A2) != 0) {
    operand_free(&A1);
    return NULL;
  }
  if (A1.nd != 0 || A2.nd != 0) {
    operand_free(&A1);
    operand_free(&A2);
    PyErr_SetString(PyExc_ValueError, "A1 and A2 must be single 6x6 matrices");
    return NULL;
  }
  A = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
  if (A == NULL) {
    operand_free(&A1);
    operand_free(&A2);
    return NULL;
  }
  memset(&d, 0, sizeof d);
  s = pfam_panel_richardson((const pfam_mat6 *)A1.data, n1, (const pfam_mat6 *)A2.data, n2, p,
                            (pfam_mat6 *)PyArray_DATA((PyArrayObject *)A), &d);
  operand_free(&A1);
  operand_free(&A2);
  if (s != PFAM_OK) {
    Py_DECREF(A);
    return raise_diag("pfam_panel_richardson", &d, NULL);
  }
  return A;
}
#endif /* PFAM_PY_CORE_ONLY */

/* ---- the rest ------------------------------------------------------------------------ */

static PyObject *py_version(PyObject *self, PyObject *unused)
{
  (void)self;
  (void)unused;
  return PyUnicode_FromString(pfam_version());
}

static int status_arg(PyObject *arg, pfam_status *s)
{
  const long x = PyLong_AsLong(arg);
  if (x == -1 && PyErr_Occurred())
    return -1;
  *s = (pfam_status)(x < INT_MIN ? INT_MIN : x > INT_MAX ? INT_MAX : (int)x);
  return 0;
}

static PyObject *py_strerror(PyObject *self, PyObject *arg)
{
  pfam_status s;
  (void)self;
  if (status_arg(arg, &s) != 0)
    return NULL;
  return PyUnicode_FromString(pfam_strerror(s));
}

static PyObject *py_status_name(PyObject *self, PyObject *arg)
{
  pfam_status s;
  (void)self;
  if (status_arg(arg, &s) != 0)
    return NULL;
  return PyUnicode_FromString(pfam_status_name(s));
}

/* _diag_format(status, where, field, message): pfam_diag_format's line for a
 * diag of these members (None for an empty field or message) */
static PyObject *py_diag_format(PyObject *self, PyObject *args)
{
  PyObject *status, *field, *message;
  const char *where;
  pfam_diag d;
  char line[PFAM_DIAG_FIELD_LEN + PFAM_DIAG_MESSAGE_LEN + 256];
  (void)self;
  if (!PyArg_ParseTuple(args, "OzOO:_diag_format", &status, &where, &field, &message))
    return NULL;
  memset(&d, 0, sizeof d);
  if (status_arg(status, &d.status) != 0)
    return NULL;
  if (field != Py_None || message != Py_None) {
    const char *f = field == Py_None ? "" : PyUnicode_AsUTF8(field);
    const char *m = message == Py_None ? "" : PyUnicode_AsUTF8(message);
    if (f == NULL || m == NULL)
      return NULL;
    snprintf(d.field, sizeof d.field, "%s", f);
    snprintf(d.message, sizeof d.message, "%s", m);
  }
  pfam_diag_format(&d, where, line, sizeof line);
  return PyUnicode_FromString(line);
}

static PyObject *py_setup(PyObject *self, PyObject *args)
{
  PyObject *c, *t, *pr, *e;
  (void)self;
  if (!PyArg_ParseTuple(args, "OOOO:_setup", &c, &t, &pr, &e))
    return NULL;
  if (!PyType_Check(t) || !PyType_IsSubtype((PyTypeObject *)t, &PyTuple_Type)) {
    PyErr_SetString(PyExc_TypeError, "_setup: Terms must be a tuple subclass");
    return NULL;
  }
  Py_XSETREF(canopy_type, Py_NewRef(c));
  Py_XSETREF(terms_type, Py_NewRef(t));
  Py_XSETREF(panel_result_type, Py_NewRef(pr));
  Py_XSETREF(make_error, Py_NewRef(e));
  return Py_NewRef(Py_None);
}

#define PFPY_FAST(name, fn, doc)                                                                   \
  {                                                                                                \
    name, (PyCFunction)(void (*)(void))fn, METH_FASTCALL | METH_KEYWORDS, doc                      \
  }

/* the wrappers of every function in api.py, their docstrings, the method
 * table's entries and the status codes */
#include "pfam_generated.c"

/* every docstring, joined from its lines */
static void pfpy_docs_init(void)
{
  size_t i, k;
  for (i = 0; i < sizeof pfpy_docs / sizeof pfpy_docs[0]; ++i) {
    char *p = pfpy_docs[i].buf;
    for (k = 0; pfpy_docs[i].lines[k] != NULL; ++k) {
      const size_t n = strlen(pfpy_docs[i].lines[k]);
      memcpy(p, pfpy_docs[i].lines[k], n);
      p += n;
    }
    *p = '\0';
  }
}

static PyMethodDef methods[] = {
    PFPY_GENERATED_METHODS{
        "version", py_version, METH_NOARGS,
        "version()\n--\n\nThe version of the compiled-in C library, \"MAJOR.MINOR.PATCH\"."},
    {"strerror", py_strerror, METH_O, "strerror(status)\n--\n\npfam_strerror's text."},
    {"status_name", py_status_name, METH_O,
     "status_name(status)\n--\n\npfam_status_name's: \"PFAM_EDOM\"."},
    {"_diag_format", py_diag_format, METH_VARARGS, NULL},
    {"_setup", py_setup, METH_VARARGS, NULL},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT,
                                    "parafoil_am._core",
                                    "The C library parafoil_am, compiled in; use the package "
                                    "parafoil_am, which re-exports these functions.",
                                    -1,
                                    methods,
                                    NULL,
                                    NULL,
                                    NULL,
                                    NULL};

PyMODINIT_FUNC PyInit__core(void)
{
  static const char *const public_names[] = {PFPY_PUBLIC_NAMES};
  PyObject *m, *names;
  size_t i;
  import_array();
  pfpy_docs_init();
  for (i = 0; i < 8; ++i) {
    canopy_attr[i] = PyUnicode_InternFromString(i < 7 ? canopy_fields[i] : "hstar");
    if (canopy_attr[i] == NULL)
      return NULL;
  }
  m = PyModule_Create(&module);
  if (m == NULL)
    return NULL;
  if (PyModule_AddIntConstant(m, "PFAM_PY_NOGIL", PFAM_PY_NOGIL) != 0)
    goto fail;
  for (i = 0; i < sizeof pfpy_statuses / sizeof pfpy_statuses[0]; ++i)
    if (PyModule_AddIntConstant(m, pfpy_statuses[i].name, pfpy_statuses[i].value) != 0)
      goto fail;
  /* _PUBLIC: the functions the package exports, in the table's order */
  names = PyTuple_New((Py_ssize_t)(sizeof public_names / sizeof public_names[0]));
  if (names == NULL)
    goto fail;
  for (i = 0; i < sizeof public_names / sizeof public_names[0]; ++i) {
    PyObject *s = PyUnicode_FromString(public_names[i]);
    if (s == NULL) {
      Py_DECREF(names);
      goto fail;
    }
    PyTuple_SET_ITEM(names, (Py_ssize_t)i, s);
  }
  if (PyModule_AddObject(m, "_PUBLIC", names) != 0) {
    Py_DECREF(names);
    goto fail;
  }
  return m;
fail:
  Py_DECREF(m);
  return NULL;
}
