/*
 * parafoil_am._core: the C library (src/, compiled into this module) for
 * Python, through CPython's and numpy's C APIs.
 *
 * Every function of the core broadcasts as a numpy ufunc does: each argument
 * has a core shape ((), (3,), (3, 3) or (6, 6)) and any leading dimensions;
 * the leading dimensions broadcast together to S, and every result has shape
 * S + its core shape. Element by element the one C function is called on the
 * same doubles, so a batch equals the scalar calls bit for bit. The loop runs
 * without the GIL from PFAM_PY_NOGIL elements on. The first element that the
 * library refuses stops the loop and raises PfamError (built by the Python
 * side, parafoil_am/__init__.py) naming its index and, for a canopy, the
 * member at fault.
 *
 * The panel functions take a mesh as (vertices, faces) arrays or the path of
 * a mesh file (OBJ or STL, told apart by content: pfam_mesh_read)
 * and release the GIL while they work.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <numpy/arrayobject.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <parafoil_am/parafoil_am.h>
#include <parafoil_am/panel.h>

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

/* Raise PfamError through the Python factory:
 * make_error(status, function, field, canopy, index, detail). Any argument
 * but the first two may be NULL (passed as None). Steals nothing. */
static PyObject *raise_pfam(int status, const char *function, const char *field,
                            PyObject *canopy, PyObject *index, const char *detail)
{
  PyObject *exc;
  if (make_error == NULL) {
    PyErr_Format(PyExc_RuntimeError, "%s failed with status %d", function, status);
    return NULL;
  }
  exc = PyObject_CallFunction(make_error, "isNOON", status, function,
                              field ? PyUnicode_FromString(field) : Py_NewRef(Py_None),
                              canopy ? canopy : Py_None, index ? index : Py_None,
                              detail ? PyUnicode_FromString(detail) : Py_NewRef(Py_None));
  if (exc != NULL) {
    PyErr_SetObject((PyObject *)Py_TYPE(exc), exc);
    Py_DECREF(exc);
  }
  return NULL;
}

/* ---- arguments -------------------------------------------------------------- */

/* METH_FASTCALL | METH_KEYWORDS arguments by name: out[i] is borrowed, NULL
 * when not given; the first nreq are required. */
static int parse_args(const char *fname, PyObject *const *args, Py_ssize_t nargs,
                      PyObject *kwnames, const char *const *names, int nreq, int nmax,
                      PyObject **out)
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
    a = (PyArrayObject *)PyArray_FromAny(obj, PyArray_DescrFromType(NPY_DOUBLE), 0, 0,
                                         NPY_ARRAY_CARRAY_RO | NPY_ARRAY_NOTSWAPPED |
                                             NPY_ARRAY_ENSUREARRAY, NULL);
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
      PyErr_Format(PyExc_ValueError, "%s must have shape (..., %ld), not %s", name, (long)c0,
                   got);
    else
      PyErr_Format(PyExc_ValueError, "%s must have shape (..., %ld, %ld), not %s", name,
                   (long)c0, (long)c1, got);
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
#define MAXOUT 6

/* one element: in[i] points at operand i's core block, out[j] at result j's;
 * returns a pfam_status */
typedef int (*kernel_fn)(void *ctx, const double *const *in, double *const *out);

typedef struct loop {
  int nin, nout;
  operand *ops;
  const char *const *names;   /* of the operands, for messages */
  int out_nd[MAXOUT];         /* core dimensions of each result */
  npy_intp out_core[MAXOUT][2];
  PyObject *out[MAXOUT];      /* results (new references) */
  PyObject *index;            /* the failing element's index, or NULL */
  int status;                 /* PFAM_OK, or the failing element's */
  int nd;                     /* broadcast leading dimensions */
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
 * L->status, L->index set, results freed) or -1 (a Python error). */
static int run_loop(loop *L, kernel_fn kernel, void *ctx)
{
  npy_intp idx[NPY_MAXDIMS], bstr[MAXOPS][NPY_MAXDIMS], n, N = 1, size[MAXOUT];
  const double *in[MAXOPS];
  double *out[MAXOUT];
  int i, j, k, status = PFAM_OK;
  L->index = NULL;
  L->status = PFAM_OK;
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
        status = kernel(ctx, in, out);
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

static const char *const canopy_fields[7] = {"span", "chord", "thickness", "arc_radius",
                                             "arc_half_angle", "k_A", "k_B"};
static const char *const canopy_names[7] = {"canopy.span",      "canopy.chord",
                                            "canopy.thickness", "canopy.arc_radius",
                                            "canopy.arc_half_angle", "canopy.k_A",
                                            "canopy.k_B"};
/* the members' names as interned strings, and "hstar" (module init) */
static PyObject *canopy_attr[8];

/* hstar from the canopy's string; -1 (no Python error) when it is not one */
static int hstar_of(PyObject *h)
{
  if (PyUnicode_Check(h)) {
    if (PyUnicode_CompareWithASCIIString(h, "quarter-theta") == 0)
      return PFAM_HSTAR_QUARTER_THETA;
    if (PyUnicode_CompareWithASCIIString(h, "arc") == 0)
      return PFAM_HSTAR_ARC;
  }
  return -1;
}

/* the canopy's seven numbers as operands ops[0..6] and its hstar; -1 on a
 * Python error (ops freed), -2 for an unknown hstar (PfamError raised) */
static int get_canopy(PyObject *c, const char *function, operand *ops, int *hstar)
{
  int i;
  PyObject *h;
  for (i = 0; i < 7; ++i)
    operand_init(&ops[i]);
  for (i = 0; i < 7; ++i) {
    PyObject *v = PyObject_GetAttr(c, canopy_attr[i]);
    int r;
    if (v == NULL) {
      PyErr_Format(PyExc_TypeError, "%s: expected a Canopy, got %s (no .%s)", function,
                   Py_TYPE(c)->tp_name, canopy_fields[i]);
      free_ops(ops, i);
      return -1;
    }
    r = get_operand(v, 0, 0, 0, canopy_names[i], &ops[i]);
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
  if (*hstar < 0) {
    PyObject *t = Py_BuildValue("(dddddddO)", 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, h);
    Py_DECREF(h);
    free_ops(ops, 7);
    if (t != NULL) {
      raise_pfam(PFAM_EINVAL, function, "hstar", t, NULL, NULL);
      Py_DECREF(t);
    }
    return -2;
  }
  Py_DECREF(h);
  return 0;
}

static void read_canopy(const double *const *in, int hstar, pfam_canopy *c)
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

/* PfamError for a canopy the library refused: the member at fault when
 * pfam_canopy_check() refuses it with the same status */
static PyObject *raise_canopy(int status, const char *function, const pfam_canopy *c,
                              PyObject *index)
{
  const char *field = NULL;
  PyObject *t;
  if (pfam_canopy_check(c, &field) != status)
    field = NULL;
  t = Py_BuildValue("(ddddddds)", c->span, c->chord, c->thickness, c->arc_radius,
                    c->arc_half_angle, c->k_A, c->k_B,
                    c->hstar == PFAM_HSTAR_ARC ? "arc" : "quarter-theta");
  if (t == NULL)
    return NULL;
  raise_pfam(status, function, field, t, index, NULL);
  Py_DECREF(t);
  return NULL;
}

/* x as repr() writes it (7.2, not 7.2000000000000002) into buf */
static int repr_of(double x, char *buf, size_t size)
{
  char *r = PyOS_double_to_string(x, 'r', 0, 0, NULL);
  if (r == NULL)
    return -1;
  snprintf(buf, size, "%s", r);
  PyMem_Free(r);
  return 0;
}

/* PfamError for a canopy pfam_corrected_terms refused. Outside the fitted
 * box (a valid canopy that pfam_corrected_check refuses) the detail says
 * the box and the quantity outside it; otherwise as raise_canopy. */
static PyObject *raise_corrected(int status, const char *function, const pfam_canopy *c,
                                 PyObject *index)
{
  const double deg = 180.0 / 3.14159265358979323846;
  const char *field = NULL;
  char x[40], detail[320];
  PyObject *t;
  if (pfam_canopy_check(c, NULL) != PFAM_OK || pfam_corrected_check(c, &field) != status ||
      field == NULL)
    return raise_canopy(status, function, c, index);
  if (strcmp(field, "span") == 0 || strcmp(field, "thickness") == 0) {
    const int ar = strcmp(field, "span") == 0;
    if (repr_of((ar ? c->span : c->thickness) / c->chord, x, sizeof x) != 0)
      return NULL;
    snprintf(detail, sizeof detail, "%s = %s", ar ? "b/c" : "t/c", x);
  } else {
    if (repr_of(c->arc_half_angle, x, sizeof x) != 0)
      return NULL;
    snprintf(detail, sizeof detail, "Theta = %s rad (%.12g deg)", x, c->arc_half_angle * deg);
  }
  snprintf(detail + strlen(detail), sizeof detail - strlen(detail),
           " is outside the corrected model's fitted box, b/c in [%g, %g], t/c in [%g, %g] "
           "and Theta in [0, %g deg]",
           PFAM_CORRECTED_AR_MIN, PFAM_CORRECTED_AR_MAX, PFAM_CORRECTED_TC_MIN,
           PFAM_CORRECTED_TC_MAX, PFAM_CORRECTED_THETA_MAX * deg);
  t = Py_BuildValue("(ddddddds)", c->span, c->chord, c->thickness, c->arc_radius,
                    c->arc_half_angle, c->k_A, c->k_B,
                    c->hstar == PFAM_HSTAR_ARC ? "arc" : "quarter-theta");
  if (t == NULL)
    return NULL;
  raise_pfam(status, function, field, t, index, detail);
  Py_DECREF(t);
  return NULL;
}

/* a Terms (tuple subclass) from four new references, stolen */
static PyObject *new_terms(PyObject *m, PyObject *I, PyObject *a_pc, PyObject *a_rc)
{
  PyTypeObject *tp = (PyTypeObject *)terms_type;
  PyObject *t;
  if (m == NULL || I == NULL || a_pc == NULL || a_rc == NULL || tp == NULL)
    goto fail;
  t = tp->tp_alloc(tp, 4);
  if (t == NULL)
    goto fail;
  PyTuple_SET_ITEM(t, 0, m);
  PyTuple_SET_ITEM(t, 1, I);
  PyTuple_SET_ITEM(t, 2, a_pc);
  PyTuple_SET_ITEM(t, 3, a_rc);
  return t;
fail:
  if (tp == NULL && !PyErr_Occurred())
    PyErr_SetString(PyExc_RuntimeError, "parafoil_am._core: _setup() was not called");
  Py_XDECREF(m);
  Py_XDECREF(I);
  Py_XDECREF(a_pc);
  Py_XDECREF(a_rc);
  return NULL;
}

typedef pfam_status (*terms_fn)(const pfam_canopy *, pfam_terms *);
/* raises the PfamError of a refused canopy (raise_canopy, raise_corrected) */
typedef PyObject *(*refusal_fn)(int, const char *, const pfam_canopy *, PyObject *);

typedef struct terms_ctx {
  terms_fn fn;
  int hstar;
  pfam_canopy c; /* the last element, the failing one after a failure */
} terms_ctx;

static int k_terms(void *vctx, const double *const *in, double *const *out)
{
  terms_ctx *ctx = (terms_ctx *)vctx;
  pfam_terms t;
  int s;
  read_canopy(in, ctx->hstar, &ctx->c);
  s = ctx->fn(&ctx->c, &t);
  if (s == PFAM_OK) {
    memcpy(out[0], t.m, sizeof t.m);
    memcpy(out[1], t.I, sizeof t.I);
    *out[2] = t.a_pc;
    *out[3] = t.a_rc;
  }
  return s;
}

static PyObject *terms_call(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                            const char *pyname, const char *function, terms_fn fn,
                            refusal_fn refused)
{
  static const char *const names[] = {"canopy"};
  PyObject *a[1];
  operand ops[7];
  terms_ctx ctx;
  loop L;
  int r;
  if (parse_args(pyname, args, nargs, kwnames, names, 1, 1, a) != 0)
    return NULL;
  if (get_canopy(a[0], function, ops, &ctx.hstar) != 0)
    return NULL;
  ctx.fn = fn;
  L.nin = 7;
  L.nout = 4;
  L.ops = ops;
  L.names = canopy_fields;
  L.out_nd[0] = L.out_nd[1] = 1;
  L.out_core[0][0] = L.out_core[1][0] = 3;
  L.out_nd[2] = L.out_nd[3] = 0;
  r = run_loop(&L, k_terms, &ctx);
  free_ops(ops, 7);
  if (r < 0)
    return NULL;
  if (r > 0) {
    refused(L.status, function, &ctx.c, L.index);
    Py_XDECREF(L.index);
    return NULL;
  }
  return new_terms(L.out[0], L.out[1], L.out[2], L.out[3]);
}

static PyObject *py_flat_terms(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                               PyObject *kwnames)
{
  (void)self;
  return terms_call(args, nargs, kwnames, "flat_terms", "pfam_flat_terms", pfam_flat_terms,
                    raise_canopy);
}

static PyObject *py_arched_terms(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                 PyObject *kwnames)
{
  (void)self;
  return terms_call(args, nargs, kwnames, "arched_terms", "pfam_arched_terms",
                    pfam_arched_terms, raise_canopy);
}

static PyObject *py_lissaman_brown_terms(PyObject *self, PyObject *const *args,
                                         Py_ssize_t nargs, PyObject *kwnames)
{
  (void)self;
  return terms_call(args, nargs, kwnames, "lissaman_brown_terms", "pfam_lissaman_brown_terms",
                    pfam_lissaman_brown_terms, raise_canopy);
}

static PyObject *py_corrected_terms(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                    PyObject *kwnames)
{
  (void)self;
  return terms_call(args, nargs, kwnames, "corrected_terms", "pfam_corrected_terms",
                    pfam_corrected_terms, raise_corrected);
}

/* ---- the canopy constructors ---------------------------------------------------- */

typedef struct ctor_ctx {
  int by_angle;
  double in[4]; /* the failing element's span, chord, thickness, angle or radius */
} ctor_ctx;

static int k_ctor(void *vctx, const double *const *in, double *const *out)
{
  ctor_ctx *ctx = (ctor_ctx *)vctx;
  pfam_canopy c;
  int s, i;
  for (i = 0; i < 4; ++i)
    ctx->in[i] = *(const double *)in[i];
  s = ctx->by_angle
          ? pfam_canopy_from_span_angle(ctx->in[0], ctx->in[1], ctx->in[2], ctx->in[3], &c)
          : pfam_canopy_from_span_radius(ctx->in[0], ctx->in[1], ctx->in[2], ctx->in[3], &c);
  if (s == PFAM_OK) {
    *out[0] = c.arc_radius;
    *out[1] = c.arc_half_angle;
  }
  return s;
}

/* The member a constructor refused, and the canopy it would have made (the
 * derived member clamped into range) for the message: the first non-finite
 * input, then pfam_canopy_check() of that canopy, then the constructor's
 * own conditions. */
static const char *ctor_field(const ctor_ctx *ctx, int status, pfam_canopy *c)
{
  static const char *const angle_names[4] = {"span", "chord", "thickness", "arc_half_angle"};
  static const char *const radius_names[4] = {"span", "chord", "thickness", "arc_radius"};
  const double b = ctx->in[0], t = ctx->in[2], x = ctx->in[3], half_pi = 2.0 * atan(1.0);
  const char *field = NULL;
  if (status == PFAM_ENONFINITE) {
    const char *const *names = ctx->by_angle ? angle_names : radius_names;
    int i;
    *c = pfam_canopy_make(b, ctx->in[1], t, ctx->by_angle ? 1.0 : x, ctx->by_angle ? x : 1.0);
    for (i = 0; i < 4; ++i)
      if (!isfinite(ctx->in[i]))
        return names[i];
    return NULL;
  }
  if (ctx->by_angle) {
    const double R = (b - t) / (2.0 * sin(x));
    *c = pfam_canopy_make(b, ctx->in[1], t, isfinite(R) ? R : 0.0, x);
  } else {
    const double s = (b - t) / (2.0 * x);
    *c = pfam_canopy_make(b, ctx->in[1], t, x, s >= 1.0 ? half_pi : s > 0.0 ? asin(s) : 0.0);
  }
  if (pfam_canopy_check(c, &field) == status && field != NULL && c->arc_half_angle > 0.0)
    return field;
  if (ctx->by_angle && !(x > 0.0 && x <= half_pi))
    return "arc_half_angle";
  if (!ctx->by_angle && !(x > 0.0))
    return "arc_radius";
  if (!(b > t))
    return "span";
  if (!ctx->by_angle && b - t > 2.0 * x)
    return "span";
  return field;
}

static PyObject *ctor_call(PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames,
                           int by_angle)
{
  static const char *const angle_names[] = {"span", "chord", "thickness", "arc_half_angle"};
  static const char *const radius_names[] = {"span", "chord", "thickness", "arc_radius"};
  const char *const *names = by_angle ? angle_names : radius_names;
  const char *function = by_angle ? "pfam_canopy_from_span_angle" : "pfam_canopy_from_span_radius";
  PyObject *a[4];
  operand ops[4];
  ctor_ctx ctx;
  loop L;
  int i, r;
  if (parse_args(by_angle ? "from_span_angle" : "from_span_radius", args, nargs, kwnames, names,
                 4, 4, a) != 0)
    return NULL;
  for (i = 0; i < 4; ++i) {
    if (get_operand(a[i], 0, 0, 0, names[i], &ops[i]) != 0) {
      free_ops(ops, i);
      return NULL;
    }
  }
  ctx.by_angle = by_angle;
  L.nin = 4;
  L.nout = 2;
  L.ops = ops;
  L.names = names;
  L.out_nd[0] = L.out_nd[1] = 0;
  r = run_loop(&L, k_ctor, &ctx);
  free_ops(ops, 4);
  if (r < 0)
    return NULL;
  if (r > 0) {
    pfam_canopy c;
    const char *field = ctor_field(&ctx, L.status, &c);
    PyObject *t = Py_BuildValue("(ddddddds)", c.span, c.chord, c.thickness, c.arc_radius,
                                c.arc_half_angle, c.k_A, c.k_B, "quarter-theta");
    if (t != NULL) {
      raise_pfam(L.status, function, field, field ? t : NULL, L.index, NULL);
      Py_DECREF(t);
    }
    Py_XDECREF(L.index);
    return NULL;
  }
  return Py_BuildValue("(NN)", L.out[0], L.out[1]);
}

static PyObject *py_from_span_angle(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                    PyObject *kwnames)
{
  (void)self;
  return ctor_call(args, nargs, kwnames, 1);
}

static PyObject *py_from_span_radius(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                     PyObject *kwnames)
{
  (void)self;
  return ctor_call(args, nargs, kwnames, 0);
}

/* ---- matrices and dynamics ----------------------------------------------------------- */

/* a Terms-like object's four members as operands ops[0..3] */
static int get_terms(PyObject *t, operand *ops)
{
  static const char *const names[4] = {"m", "I", "a_pc", "a_rc"};
  static const char *const full[4] = {"terms.m", "terms.I", "terms.a_pc", "terms.a_rc"};
  int i;
  for (i = 0; i < 4; ++i) {
    PyObject *v;
    int r;
    if (terms_type != NULL && Py_IS_TYPE(t, (PyTypeObject *)terms_type)) {
      v = PyTuple_GET_ITEM(t, i);
      Py_INCREF(v);
    } else {
      v = PyObject_GetAttrString(t, names[i]);
      if (v == NULL) {
        PyErr_Format(PyExc_TypeError, "terms must be a Terms (m, I, a_pc, a_rc), not %s",
                     Py_TYPE(t)->tp_name);
        free_ops(ops, i);
        return -1;
      }
    }
    r = get_operand(v, i < 2 ? 1 : 0, 3, 0, full[i], &ops[i]);
    Py_DECREF(v);
    if (r != 0) {
      free_ops(ops, i);
      return -1;
    }
  }
  return 0;
}

static int k_matrix(void *ctx, const double *const *in, double *const *out)
{
  pfam_terms t;
  (void)ctx;
  memcpy(t.m, in[0], sizeof t.m);
  memcpy(t.I, in[1], sizeof t.I);
  t.a_pc = in[2][0];
  t.a_rc = in[3][0];
  return pfam_matrix(&t, in[4][0], in[5], (pfam_mat6 *)out[0]);
}

/* the common end of a call: the results, or PfamError for a failed element */
static PyObject *finish(loop *L, int r, const char *function)
{
  if (r < 0)
    return NULL;
  if (r > 0) {
    raise_pfam(L->status, function, NULL, NULL, L->index, NULL);
    Py_XDECREF(L->index);
    return NULL;
  }
  if (L->nout == 1)
    return L->out[0];
  if (L->nout == 2)
    return Py_BuildValue("(NN)", L->out[0], L->out[1]);
  return NULL;
}

static void set_out(loop *L, int nout, const int *nd, npy_intp c0)
{
  int j;
  L->nout = nout;
  for (j = 0; j < nout; ++j) {
    L->out_nd[j] = nd[j];
    L->out_core[j][0] = c0;
    L->out_core[j][1] = c0;
  }
}

static const int ND_MAT[1] = {2}, ND_VEC2[2] = {1, 1}, ND_SCALAR2[2] = {0, 0};

static PyObject *py_matrix(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                           PyObject *kwnames)
{
  static const char *const names[] = {"terms", "rho", "o"};
  static const char *const opnames[] = {"terms.m", "terms.I", "terms.a_pc", "terms.a_rc",
                                        "rho", "o"};
  PyObject *a[3];
  operand ops[6];
  loop L;
  int r;
  (void)self;
  if (parse_args("matrix", args, nargs, kwnames, names, 3, 3, a) != 0 || get_terms(a[0], ops))
    return NULL;
  if (get_operand(a[1], 0, 0, 0, "rho", &ops[4]) != 0) {
    free_ops(ops, 4);
    return NULL;
  }
  if (get_operand(a[2], 1, 3, 0, "o", &ops[5]) != 0) {
    free_ops(ops, 5);
    return NULL;
  }
  L.nin = 6;
  L.ops = ops;
  L.names = opnames;
  set_out(&L, 1, ND_MAT, 6);
  r = run_loop(&L, k_matrix, NULL);
  free_ops(ops, 6);
  return finish(&L, r, "pfam_matrix");
}

/* Parse the arguments of a plain function: each a float64 operand with the
 * core shape given by cores ("s" scalar, "v" 3-vector, "m" 3x3, "M" 6x6);
 * the first nreq required, the rest default to the values in defaults. */
static int get_plain(const char *pyname, PyObject *const *args, Py_ssize_t nargs,
                     PyObject *kwnames, const char *const *names, const char *cores, int nreq,
                     int nmax, operand *ops, PyObject **extra)
{
  PyObject *a[MAXOPS];
  int n = (int)strlen(cores), i;
  if (parse_args(pyname, args, nargs, kwnames, names, nreq, nmax, a) != 0)
    return -1;
  for (i = 0; i < n; ++i) {
    const char k = cores[i];
    const int nd = k == 's' ? 0 : k == 'v' ? 1 : 2;
    const npy_intp c = k == 'M' ? 6 : 3;
    if (get_operand(a[i], nd, c, c, names[i], &ops[i]) != 0) {
      free_ops(ops, i);
      return -1;
    }
  }
  for (i = n; i < nmax; ++i)
    extra[i - n] = a[i];
  return 0;
}

static int k_translate(void *ctx, const double *const *in, double *const *out)
{
  (void)ctx;
  return pfam_translate((const pfam_mat6 *)in[0], in[1], (pfam_mat6 *)out[0]);
}

static PyObject *py_translate(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                              PyObject *kwnames)
{
  static const char *const names[] = {"A", "d"};
  operand ops[2];
  loop L;
  int r;
  (void)self;
  if (get_plain("translate", args, nargs, kwnames, names, "Mv", 2, 2, ops, NULL) != 0)
    return NULL;
  L.nin = 2;
  L.ops = ops;
  L.names = names;
  set_out(&L, 1, ND_MAT, 6);
  r = run_loop(&L, k_translate, NULL);
  free_ops(ops, 2);
  return finish(&L, r, "pfam_translate");
}

static int k_centres(void *ctx, const double *const *in, double *const *out)
{
  (void)ctx;
  return pfam_centres((const pfam_mat6 *)in[0], out[0], out[1]);
}

static PyObject *py_centres(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                            PyObject *kwnames)
{
  static const char *const names[] = {"A_c"};
  operand ops[1];
  loop L;
  int r;
  (void)self;
  if (get_plain("centres", args, nargs, kwnames, names, "M", 1, 1, ops, NULL) != 0)
    return NULL;
  L.nin = 1;
  L.ops = ops;
  L.names = names;
  set_out(&L, 2, ND_SCALAR2, 0);
  r = run_loop(&L, k_centres, NULL);
  free_ops(ops, 1);
  return finish(&L, r, "pfam_centres");
}

static int k_rigid(void *ctx, const double *const *in, double *const *out)
{
  (void)ctx;
  return pfam_rigid_matrix(in[0][0], in[1],
                           (const pfam_mat3 *)in[2], (pfam_mat6 *)out[0]);
}

static PyObject *py_rigid_matrix(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                 PyObject *kwnames)
{
  static const char *const names[] = {"mass", "r_cg", "J_cg"};
  operand ops[3];
  loop L;
  int r;
  (void)self;
  if (get_plain("rigid_matrix", args, nargs, kwnames, names, "svm", 3, 3, ops, NULL) != 0)
    return NULL;
  L.nin = 3;
  L.ops = ops;
  L.names = names;
  set_out(&L, 1, ND_MAT, 6);
  r = run_loop(&L, k_rigid, NULL);
  free_ops(ops, 3);
  return finish(&L, r, "pfam_rigid_matrix");
}

static int k_momentum(void *ctx, const double *const *in, double *const *out)
{
  (void)ctx;
  return pfam_momentum((const pfam_mat6 *)in[0], in[1], in[2],
                       out[0], out[1]);
}

static PyObject *py_momentum(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                             PyObject *kwnames)
{
  static const char *const names[] = {"A", "v", "w"};
  operand ops[3];
  loop L;
  int r;
  (void)self;
  if (get_plain("momentum", args, nargs, kwnames, names, "Mvv", 3, 3, ops, NULL) != 0)
    return NULL;
  L.nin = 3;
  L.ops = ops;
  L.names = names;
  set_out(&L, 2, ND_VEC2, 3);
  r = run_loop(&L, k_momentum, NULL);
  free_ops(ops, 3);
  return finish(&L, r, "pfam_momentum");
}

/* omit_munk: any truth value, as the flags of the C call */
static int flags_of(PyObject *omit, unsigned *flags)
{
  int t;
  *flags = 0u;
  if (omit == NULL)
    return 0;
  if ((t = PyObject_IsTrue(omit)) < 0)
    return -1;
  *flags = t ? PFAM_OMIT_MUNK : 0u;
  return 0;
}

static int k_nonlinear(void *ctx, const double *const *in, double *const *out)
{
  return pfam_nonlinear((const pfam_mat6 *)in[0], in[1], in[2],
                        *(const unsigned *)ctx, out[0], out[1]);
}

static PyObject *py_nonlinear(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                              PyObject *kwnames)
{
  static const char *const names[] = {"A", "v", "w", "omit_munk"};
  operand ops[3];
  PyObject *omit[1];
  unsigned flags;
  loop L;
  int r;
  (void)self;
  if (get_plain("nonlinear", args, nargs, kwnames, names, "Mvv", 3, 4, ops, omit) != 0)
    return NULL;
  if (flags_of(omit[0], &flags) != 0) {
    free_ops(ops, 3);
    return NULL;
  }
  L.nin = 3;
  L.ops = ops;
  L.names = names;
  set_out(&L, 2, ND_VEC2, 3);
  r = run_loop(&L, k_nonlinear, &flags);
  free_ops(ops, 3);
  return finish(&L, r, "pfam_nonlinear");
}

static int k_accelerations(void *ctx, const double *const *in, double *const *out)
{
  return pfam_accelerations((const pfam_mat6 *)in[0], (const pfam_mat6 *)in[1],
                            in[2], in[3], in[4],
                            in[5], in[6], *(const unsigned *)ctx,
                            out[0], out[1]);
}

static PyObject *py_accelerations(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                  PyObject *kwnames)
{
  static const char *const names[] = {"A_real", "A_app", "v", "w", "wind", "f_ext", "g_ext",
                                      "omit_munk"};
  operand ops[7];
  PyObject *omit[1];
  unsigned flags;
  loop L;
  int r;
  (void)self;
  if (get_plain("accelerations", args, nargs, kwnames, names, "MMvvvvv", 7, 8, ops, omit) != 0)
    return NULL;
  if (flags_of(omit[0], &flags) != 0) {
    free_ops(ops, 7);
    return NULL;
  }
  L.nin = 7;
  L.ops = ops;
  L.names = names;
  set_out(&L, 2, ND_VEC2, 3);
  r = run_loop(&L, k_accelerations, &flags);
  free_ops(ops, 7);
  return finish(&L, r, "pfam_accelerations");
}

static int k_ellipsoid(void *ctx, const double *const *in, double *const *out)
{
  (void)ctx;
  return pfam_ellipsoid_matrix(in[0], in[1][0],
                               (pfam_mat6 *)out[0]);
}

static PyObject *py_ellipsoid_matrix(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                     PyObject *kwnames)
{
  static const char *const names[] = {"semi_axes", "rho"};
  operand ops[2];
  loop L;
  int r;
  (void)self;
  if (get_plain("ellipsoid_matrix", args, nargs, kwnames, names, "vs", 2, 2, ops, NULL) != 0)
    return NULL;
  L.nin = 2;
  L.ops = ops;
  L.names = names;
  set_out(&L, 1, ND_MAT, 6);
  r = run_loop(&L, k_ellipsoid, NULL);
  free_ops(ops, 2);
  return finish(&L, r, "pfam_ellipsoid_matrix");
}

typedef struct air_ctx {
  int hstar;
  pfam_canopy c;
} air_ctx;

static int k_air(void *vctx, const double *const *in, double *const *out)
{
  air_ctx *ctx = (air_ctx *)vctx;
  read_canopy(in, ctx->hstar, &ctx->c);
  return pfam_enclosed_air_matrix(&ctx->c, in[7][0], in[8],
                                  (pfam_mat6 *)out[0]);
}

static PyObject *py_enclosed_air_matrix(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                        PyObject *kwnames)
{
  static const char *const names[] = {"canopy", "rho", "o"};
  static const char *const opnames[] = {"span", "chord", "thickness", "arc_radius",
                                        "arc_half_angle", "k_A", "k_B", "rho", "o"};
  PyObject *a[3];
  operand ops[9];
  air_ctx ctx;
  loop L;
  int r;
  (void)self;
  if (parse_args("enclosed_air_matrix", args, nargs, kwnames, names, 2, 3, a) != 0)
    return NULL;
  if (get_canopy(a[0], "pfam_enclosed_air_matrix", ops, &ctx.hstar) != 0)
    return NULL;
  if (get_operand(a[1], 0, 0, 0, "rho", &ops[7]) != 0) {
    free_ops(ops, 7);
    return NULL;
  }
  if (a[2] == NULL) {
    operand_init(&ops[8]);
    ops[8].buf[0] = ops[8].buf[1] = ops[8].buf[2] = 0.0;
    ops[8].data = ops[8].buf;
  } else if (get_operand(a[2], 1, 3, 0, "o", &ops[8]) != 0) {
    free_ops(ops, 8);
    return NULL;
  }
  L.nin = 9;
  L.ops = ops;
  L.names = opnames;
  set_out(&L, 1, ND_MAT, 6);
  r = run_loop(&L, k_air, &ctx);
  free_ops(ops, 9);
  if (r > 0) {
    /* the canopy's member when pfam_canopy_check() names one; else the
     * library's message (R_m < t/2, rho, o) */
    const char *field = NULL;
    if (pfam_canopy_check(&ctx.c, &field) == L.status) {
      raise_canopy(L.status, "pfam_enclosed_air_matrix", &ctx.c, L.index);
      Py_XDECREF(L.index);
      return NULL;
    }
  }
  return finish(&L, r, "pfam_enclosed_air_matrix");
}

/* ---- meshes ----------------------------------------------------------------------- */

/* A mesh that either borrows numpy arrays (faces copied when they have 3
 * columns) or was made by the library */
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

/* The mesh file at path, OBJ or STL by its content */
static int read_file(PyObject *path, const char *function, pfam_mesh *m)
{
  PyThreadState *save;
  PyObject *bytes = NULL;
  char why[PFAM_WHY_LEN];
  int s;
  if (!PyUnicode_FSConverter(path, &bytes))
    return -1;
  why[0] = '\0';
  save = PyEval_SaveThread();
  s = pfam_mesh_read(PyBytes_AS_STRING(bytes), m, why);
  PyEval_RestoreThread(save);
  Py_DECREF(bytes);
  if (s != PFAM_OK) {
    raise_pfam(s, function, NULL, NULL, NULL, why[0] ? why : NULL);
    return -1;
  }
  return 0;
}

/* (vertices, faces) arrays, or a path when faces is NULL or None */
static int get_mesh(PyObject *vertices, PyObject *faces, const char *function, mesh_arg *out)
{
  PyArrayObject *v, *f, *f4;
  PyArray_Descr *kind;
  npy_intp nf, ncol, i, k;
  memset(out, 0, sizeof *out);
  if ((faces == NULL || faces == Py_None) && is_path(vertices)) {
    if (read_file(vertices, function, &out->m) != 0)
      return -1;
    out->library = 1;
    return 0;
  }
  if (faces == NULL || faces == Py_None) {
    PyErr_Format(PyExc_TypeError, "%s: give (vertices, faces) or the path of a mesh file",
                 function);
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
    PyArrayObject *fl = (PyArrayObject *)PyArray_FromAny((PyObject *)f,
                                                         PyArray_DescrFromType(NPY_LONG), 2, 2,
                                                         NPY_ARRAY_CARRAY_RO |
                                                             NPY_ARRAY_FORCECAST,
                                                         NULL);
    Py_DECREF(f);
    if (fl == NULL)
      goto fail;
    dims[0] = nf;
    dims[1] = 4;
    f4 = (PyArrayObject *)PyArray_SimpleNew(2, dims, NPY_LONG);
    if (f4 == NULL) {
      Py_DECREF(fl);
      goto fail;
    }
    for (i = 0; i < nf; ++i) {
      const long *src = (const long *)PyArray_GETPTR2(fl, i, 0);
      long *dst = (long *)PyArray_GETPTR2(f4, i, 0);
      for (k = 0; k < ncol; ++k)
        dst[k] = src[k];
      if (ncol == 3)
        dst[3] = -1;
      for (k = 0; k < 3; ++k) {
        if (dst[k] < 0) {
          PyErr_Format(PyExc_ValueError,
                       "faces[%ld, %ld] = %ld: vertex indices are 0-based and >= 0 (a "
                       "negative 4th index marks a triangle)",
                       (long)i, (long)k, dst[k]);
          Py_DECREF(fl);
          Py_DECREF(f4);
          goto fail;
        }
      }
      if (dst[3] < 0)
        dst[3] = -1;
    }
    Py_DECREF(fl);
  }
  out->f = f4;
  out->m.nv = (size_t)PyArray_DIM(v, 0);
  out->m.nf = (size_t)nf;
  out->m.v = (double(*)[3])PyArray_DATA(v);
  out->m.f = (long(*)[4])PyArray_DATA(f4);
  return 0;
fail:
  mesh_arg_free(out);
  return -1;
}

/* (vertices (V, 3) float64, faces (F, 4) int, -1 in the 4th column of a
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
  f = PyArray_SimpleNew(2, df, NPY_LONG);
  if (v == NULL || f == NULL) {
    Py_XDECREF(v);
    Py_XDECREF(f);
    return NULL;
  }
  if (m->nv > 0)
    memcpy(PyArray_DATA((PyArrayObject *)v), m->v, m->nv * sizeof *m->v);
  for (i = 0; i < m->nf; ++i) {
    long *dst = (long *)PyArray_GETPTR2((PyArrayObject *)f, (npy_intp)i, 0);
    dst[0] = m->f[i][0];
    dst[1] = m->f[i][1];
    dst[2] = m->f[i][2];
    if (quads)
      dst[3] = m->f[i][3] >= 0 ? m->f[i][3] : -1;
  }
  return Py_BuildValue("(NN)", v, f);
}

static PyObject *py_read_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                              PyObject *kwnames)
{
  static const char *const names[] = {"path"};
  PyObject *a[1], *r;
  pfam_mesh m;
  (void)self;
  if (parse_args("read_mesh", args, nargs, kwnames, names, 1, 1, a) != 0)
    return NULL;
  memset(&m, 0, sizeof m);
  if (read_file(a[0], "pfam_mesh_read", &m) != 0)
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
  int s;
  (void)self;
  if (parse_args("write_mesh", args, nargs, kwnames, names, 3, 3, a) != 0)
    return NULL;
  if (get_mesh(a[1], a[2], "pfam_mesh_write_obj", &mesh) != 0)
    return NULL;
  if (!PyUnicode_FSConverter(a[0], &bytes)) {
    mesh_arg_free(&mesh);
    return NULL;
  }
  save = PyEval_SaveThread();
  s = pfam_mesh_write_obj(&mesh.m, PyBytes_AS_STRING(bytes));
  PyEval_RestoreThread(save);
  Py_DECREF(bytes);
  mesh_arg_free(&mesh);
  if (s != PFAM_OK)
    return raise_pfam(s, "pfam_mesh_write_obj", NULL, NULL, NULL, NULL);
  return Py_NewRef(Py_None);
}

static PyObject *py_check_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                               PyObject *kwnames)
{
  PyThreadState *save;
  static const char *const names[] = {"vertices", "faces"};
  PyObject *a[2];
  mesh_arg mesh;
  char why[PFAM_WHY_LEN];
  int s;
  (void)self;
  if (parse_args("check_mesh", args, nargs, kwnames, names, 1, 2, a) != 0)
    return NULL;
  if (get_mesh(a[0], a[1], "pfam_mesh_check", &mesh) != 0)
    return NULL;
  why[0] = '\0';
  save = PyEval_SaveThread();
  s = pfam_mesh_check(&mesh.m, why);
  PyEval_RestoreThread(save);
  mesh_arg_free(&mesh);
  if (s != PFAM_OK)
    return raise_pfam(s, "pfam_mesh_check", NULL, NULL, NULL, why[0] ? why : NULL);
  return Py_NewRef(Py_None);
}

/* panel counts for about n panels, as pfam-panel chooses them:
 * n_around = n_span = 10 n_tip, n = 1.2 n_around^2 (1920: 40, 40, 4) */
static void panel_counts(long n, int *na, int *ns, int *nt)
{
  int a = 2 * (int)floor(0.5 * sqrt((double)n / 1.2) + 0.5);
  if (a < 8)
    a = 8;
  *na = a;
  *ns = a;
  *nt = a / 10 > 0 ? a / 10 : 1;
}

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

/* one canopy (every member a plain number) */
static int scalar_canopy(PyObject *c, const char *function, pfam_canopy *out)
{
  operand ops[7];
  int hstar, i;
  if (get_canopy(c, function, ops, &hstar) != 0)
    return -1;
  for (i = 0; i < 7; ++i) {
    if (ops[i].nd != 0) {
      PyErr_Format(PyExc_ValueError, "%s takes one canopy: canopy.%s is an array", function,
                   canopy_fields[i]);
      free_ops(ops, 7);
      return -1;
    }
  }
  {
    const double *in[7];
    for (i = 0; i < 7; ++i)
      in[i] = ops[i].data;
    read_canopy(in, hstar, out);
  }
  free_ops(ops, 7);
  return 0;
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

/* The section of canopy_mesh(): the name as pfam-panel takes it
 * (pfam_section_parse), camber and camber_position over its own; a naca4
 * name's thickness digits must be the canopy's t/c within 0.005 (the canopy
 * gives t, as pfam-panel's --thickness does). Returns 0, or -1 with an
 * exception. */
static int section_arg(PyObject *spec, PyObject *camber, PyObject *position,
                       const pfam_canopy *c, pfam_section *out)
{
  pfam_section sec = pfam_section_ellipse();
  double tr = 0.0, x = 0.0;
  int k;
  if (spec != NULL && spec != Py_None) {
    const char *name;
    int st;
    if (!PyUnicode_Check(spec)) {
      PyErr_Format(PyExc_TypeError, "section must be a str, not %s", Py_TYPE(spec)->tp_name);
      return -1;
    }
    name = PyUnicode_AsUTF8(spec);
    if (name == NULL)
      return -1;
    st = pfam_section_parse(name, &sec, &tr);
    if (st != PFAM_OK) {
      raise_pfam(st, "pfam_section_parse", "section", NULL, NULL,
                 "section must be 'ellipse', 'naca4:MPXX' (four digits: camber M% at P0% of "
                 "the chord, both 0 or neither; thickness XX% above 0) or 'clarky'");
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
                 "section %R is %s thick, but the canopy's t/c is %s: give digits that match",
                 spec, have, want);
    return -1;
  }
  *out = sec;
  return 0;
}

static PyObject *py_canopy_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                PyObject *kwnames)
{
  PyThreadState *save;
  static const char *const names[] = {"canopy", "panels",  "n_around",       "n_span",
                                      "n_tip",  "section", "camber", "camber_position"};
  PyObject *a[8], *r;
  pfam_canopy c;
  pfam_section sec;
  pfam_mesh m;
  long panels = 1920, na = 0, ns = 0, nt = 0;
  int ina, ins, int_, s;
  double ym, yt;
  (void)self;
  if (parse_args("canopy_mesh", args, nargs, kwnames, names, 1, 8, a) != 0)
    return NULL;
  if (scalar_canopy(a[0], "pfam_mesh_canopy", &c) != 0)
    return NULL;
  if (section_arg(a[5], a[6], a[7], &c, &sec) != 0)
    return NULL;
  if (int_arg(a[1], "panels", 16, 20000000, &panels) < 0)
    return NULL;
  panel_counts(panels, &ina, &ins, &int_);
  na = ina;
  ns = ins;
  nt = int_;
  if (int_arg(a[2], "n_around", 8, 4096, &na) < 0 || int_arg(a[3], "n_span", 2, 4096, &ns) < 0 ||
      int_arg(a[4], "n_tip", 1, 256, &nt) < 0)
    return NULL;
  memset(&m, 0, sizeof m);
  save = PyEval_SaveThread();
  s = pfam_mesh_canopy_section(&c, &sec, (int)na, (int)ns, (int)nt, &m);
  PyEval_RestoreThread(save);
  if (s != PFAM_OK) {
    if (pfam_canopy_check(&c, NULL) == s)
      return raise_canopy(s, "pfam_mesh_canopy", &c, NULL);
    if (pfam_section_eval(&sec, 0.1, 0.5, &ym, &yt) == s)
      return raise_pfam(s, "pfam_mesh_canopy_section", "section", NULL, NULL,
                        "camber must be 0 to 0.2, and camber_position (for the NACA mean "
                        "line) in (0.05, 0.95)");
    return raise_pfam(s, "pfam_mesh_canopy", NULL, NULL, NULL,
                      s == PFAM_EDOM && (na % 2 || ns % 2) ? "n_around and n_span must be even"
                                                           : NULL);
  }
  r = mesh_to_arrays(&m);
  pfam_mesh_free(&m);
  return r;
}

static PyObject *py_ellipsoid_mesh(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                   PyObject *kwnames)
{
  static const char *const names[] = {"semi_axes", "polar_axis", "n_around", "n_along"};
  PyObject *a[4], *r;
  operand ax;
  pfam_mesh m;
  long polar = 0, na = 32, nl = 16;
  int s;
  (void)self;
  if (parse_args("ellipsoid_mesh", args, nargs, kwnames, names, 1, 4, a) != 0)
    return NULL;
  if (int_arg(a[1], "polar_axis", 0, 2, &polar) < 0 ||
      int_arg(a[2], "n_around", 8, 4096, &na) < 0 || int_arg(a[3], "n_along", 2, 4096, &nl) < 0)
    return NULL;
  if (get_operand(a[0], 1, 3, 0, "semi_axes", &ax) != 0)
    return NULL;
  if (ax.nd != 0) {
    operand_free(&ax);
    PyErr_SetString(PyExc_ValueError, "ellipsoid_mesh takes one ellipsoid: semi_axes (3,)");
    return NULL;
  }
  memset(&m, 0, sizeof m);
  s = pfam_mesh_ellipsoid(ax.data, (int)polar, (int)na, (int)nl, &m);
  operand_free(&ax);
  if (s != PFAM_OK)
    return raise_pfam(s, "pfam_mesh_ellipsoid", NULL, NULL, NULL,
                      s == PFAM_EDOM && na % 2 ? "n_around must be even" : NULL);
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
  char why[PFAM_WHY_LEN];
  npy_intp dims[2] = {6, 6};
  PyObject *A;
  int s;
  (void)self;
  if (parse_args("mesh_air_matrix", args, nargs, kwnames, names, 1, 4, a) != 0)
    return NULL;
  if (float_arg(a[2], "rho", &rho) != 0 || point_arg(a[3], "o", o) != 0)
    return NULL;
  if (get_mesh(a[0], a[1], "pfam_mesh_air_matrix", &mesh) != 0)
    return NULL;
  A = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
  if (A == NULL) {
    mesh_arg_free(&mesh);
    return NULL;
  }
  why[0] = '\0';
  save = PyEval_SaveThread();
  s = pfam_mesh_air_matrix(&mesh.m, rho, o, (pfam_mat6 *)PyArray_DATA((PyArrayObject *)A), why);
  PyEval_RestoreThread(save);
  mesh_arg_free(&mesh);
  if (s != PFAM_OK) {
    Py_DECREF(A);
    return raise_pfam(s, "pfam_mesh_air_matrix", NULL, NULL, NULL, why[0] ? why : NULL);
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

static PyObject *py_panel_solve(PyObject *self, PyObject *const *args, Py_ssize_t nargs,
                                PyObject *kwnames)
{
  PyThreadState *save;
  static const char *const names[] = {"vertices",       "faces",         "ref",
                                      "density",        "symmetry",      "solver",
                                      "exact_diameters", "tolerance",    "max_iterations",
                                      "progress",       "method",        "far_tolerance",
                                      "threads"};
  static const char *const method_names[] = {"auto", "dense", "fast"};
  PyObject *a[13], *A, *r;
  mesh_arg mesh;
  pfam_panel_options opt = pfam_panel_defaults();
  pfam_panel_result res;
  progress_ctx prog = {NULL, NULL};
  double ref[3] = {0.0, 0.0, 0.0}, rho = 1.0;
  long maxit = opt.max_iterations, threads = opt.threads;
  char why[PFAM_WHY_LEN];
  npy_intp dims[2] = {6, 6};
  int s;
  (void)self;
  if (parse_args("panel_solve", args, nargs, kwnames, names, 1, 13, a) != 0)
    return NULL;
  if (point_arg(a[2], "ref", ref) != 0 || float_arg(a[3], "density", &rho) != 0 ||
      float_arg(a[6], "exact_diameters", &opt.exact_diameters) != 0 ||
      float_arg(a[7], "tolerance", &opt.tolerance) != 0 ||
      float_arg(a[11], "far_tolerance", &opt.far_tolerance) != 0)
    return NULL;
  if (a[10] != NULL && a[10] != Py_None) {
    int k, found = -1;
    for (k = 0; k < 3 && PyUnicode_Check(a[10]); ++k)
      if (PyUnicode_CompareWithASCIIString(a[10], method_names[k]) == 0)
        found = k;
    if (found < 0) {
      PyErr_Format(PyExc_ValueError, "method must be 'auto', 'dense' or 'fast', not %R", a[10]);
      return NULL;
    }
    opt.method = found == 0 ? PFAM_PANEL_AUTO : found == 1 ? PFAM_PANEL_DENSE : PFAM_PANEL_FAST;
  }
  if (int_arg(a[12], "threads", 0, 1024, &threads) < 0)
    return NULL;
  opt.threads = (int)threads;
  if (a[4] != NULL) {
    const int t = PyObject_IsTrue(a[4]);
    if (t < 0)
      return NULL;
    opt.symmetry = t;
  }
  if (a[5] != NULL && a[5] != Py_None) {
    if (PyUnicode_Check(a[5]) && PyUnicode_CompareWithASCIIString(a[5], "gmres") == 0) {
      opt.solver = PFAM_PANEL_GMRES;
    } else if (PyUnicode_Check(a[5]) && PyUnicode_CompareWithASCIIString(a[5], "lu") == 0) {
      opt.solver = PFAM_PANEL_LU;
    } else {
      PyErr_Format(PyExc_ValueError, "solver must be 'gmres' or 'lu', not %R", a[5]);
      return NULL;
    }
  }
  if (int_arg(a[8], "max_iterations", 1, 1000000, &maxit) < 0)
    return NULL;
  opt.max_iterations = (int)maxit;
  if (a[9] != NULL && a[9] != Py_None) {
    if (!PyCallable_Check(a[9])) {
      PyErr_SetString(PyExc_TypeError, "progress must be callable: progress(stage, fraction)");
      return NULL;
    }
    prog.fn = a[9];
    opt.progress = on_progress;
    opt.progress_ctx = &prog;
  }
  if (get_mesh(a[0], a[1], "pfam_panel_solve", &mesh) != 0)
    return NULL;
  why[0] = '\0';
  save = PyEval_SaveThread();
  s = pfam_panel_solve(&mesh.m, ref, rho, &opt, &res, why);
  PyEval_RestoreThread(save);
  mesh_arg_free(&mesh);
  if (prog.error != NULL) {
    PyErr_Restore(Py_NewRef(PyTuple_GET_ITEM(prog.error, 0)),
                  Py_NewRef(PyTuple_GET_ITEM(prog.error, 1)),
                  PyTuple_GET_ITEM(prog.error, 2) == Py_None
                      ? NULL
                      : Py_NewRef(PyTuple_GET_ITEM(prog.error, 2)));
    Py_DECREF(prog.error);
    return NULL;
  }
  if (s != PFAM_OK)
    return raise_pfam(s, "pfam_panel_solve", NULL, NULL, NULL, why[0] ? why : NULL);
  A = PyArray_SimpleNew(2, dims, NPY_DOUBLE);
  if (A == NULL)
    return NULL;
  memcpy(PyArray_DATA((PyArrayObject *)A), &res.A, sizeof res.A);
  if (panel_result_type == NULL) {
    Py_DECREF(A);
    PyErr_SetString(PyExc_RuntimeError, "parafoil_am._core: _setup() was not called");
    return NULL;
  }
  r = PyObject_CallFunction(panel_result_type, "Ndnnindddds", A, res.asymmetry,
                            (Py_ssize_t)res.panels, (Py_ssize_t)res.unknowns, res.iterations,
                            (Py_ssize_t)res.bytes, res.seconds_assembly, res.seconds_solve,
                            res.seconds, res.size_ratio,
                            res.method == PFAM_PANEL_FAST ? "fast" : "dense");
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
  s = pfam_panel_richardson((const pfam_mat6 *)A1.data, n1, (const pfam_mat6 *)A2.data, n2, p,
                            (pfam_mat6 *)PyArray_DATA((PyArrayObject *)A));
  operand_free(&A1);
  operand_free(&A2);
  if (s != PFAM_OK) {
    Py_DECREF(A);
    return raise_pfam(s, "pfam_panel_richardson", NULL, NULL, NULL, NULL);
  }
  return A;
}

/* ---- the rest ------------------------------------------------------------------------ */

static PyObject *py_version(PyObject *self, PyObject *unused)
{
  (void)self;
  (void)unused;
  return PyUnicode_FromString(pfam_version());
}

static PyObject *py_strerror(PyObject *self, PyObject *arg)
{
  long s = PyLong_AsLong(arg);
  (void)self;
  if (s == -1 && PyErr_Occurred())
    return NULL;
  return PyUnicode_FromString(pfam_strerror((pfam_status)s));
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

#define FAST(name, fn, doc)                                                                     \
  {                                                                                             \
    name, (PyCFunction)(void (*)(void))fn, METH_FASTCALL | METH_KEYWORDS, doc                   \
  }

#include "pfam_docs.h"

static PyMethodDef methods[] = {
    FAST("flat_terms", py_flat_terms, DOC_FLAT_TERMS),
    FAST("arched_terms", py_arched_terms, DOC_ARCHED_TERMS),
    FAST("lissaman_brown_terms", py_lissaman_brown_terms, DOC_LISSAMAN_BROWN_TERMS),
    FAST("corrected_terms", py_corrected_terms, DOC_CORRECTED_TERMS),
    FAST("_from_span_angle", py_from_span_angle, NULL),
    FAST("_from_span_radius", py_from_span_radius, NULL),
    FAST("matrix", py_matrix, DOC_MATRIX),
    FAST("translate", py_translate, DOC_TRANSLATE),
    FAST("centres", py_centres, DOC_CENTRES),
    FAST("rigid_matrix", py_rigid_matrix, DOC_RIGID_MATRIX),
    FAST("momentum", py_momentum, DOC_MOMENTUM),
    FAST("nonlinear", py_nonlinear, DOC_NONLINEAR),
    FAST("accelerations", py_accelerations, DOC_ACCELERATIONS),
    FAST("ellipsoid_matrix", py_ellipsoid_matrix, DOC_ELLIPSOID_MATRIX),
    FAST("enclosed_air_matrix", py_enclosed_air_matrix, DOC_ENCLOSED_AIR_MATRIX),
    FAST("read_mesh", py_read_mesh, DOC_READ_MESH),
    FAST("write_mesh", py_write_mesh, DOC_WRITE_MESH),
    FAST("check_mesh", py_check_mesh, DOC_CHECK_MESH),
    FAST("canopy_mesh", py_canopy_mesh, DOC_CANOPY_MESH),
    FAST("ellipsoid_mesh", py_ellipsoid_mesh, DOC_ELLIPSOID_MESH),
    FAST("mesh_air_matrix", py_mesh_air_matrix, DOC_MESH_AIR_MATRIX),
    FAST("panel_solve", py_panel_solve, DOC_PANEL_SOLVE),
    FAST("panel_richardson", py_panel_richardson, DOC_PANEL_RICHARDSON),
    {"version", py_version, METH_NOARGS, DOC_VERSION},
    {"strerror", py_strerror, METH_O, "strerror(status)\n--\n\npfam_strerror's text."},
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
  PyObject *m;
  import_array();
  {
    int i;
    for (i = 0; i < 8; ++i) {
      canopy_attr[i] = PyUnicode_InternFromString(i < 7 ? canopy_fields[i] : "hstar");
      if (canopy_attr[i] == NULL)
        return NULL;
    }
  }
  m = PyModule_Create(&module);
  if (m == NULL)
    return NULL;
  if (PyModule_AddIntConstant(m, "PFAM_PY_NOGIL", PFAM_PY_NOGIL) != 0 ||
      PyModule_AddIntConstant(m, "WHY_LEN", PFAM_WHY_LEN) != 0) {
    Py_DECREF(m);
    return NULL;
  }
  return m;
}
