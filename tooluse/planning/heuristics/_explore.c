/* The relaxed exploration of relaxed.py (RelaxedTask._buckets) in C: the same generalized
 * Dijkstra over facts, with the same order of settling and so the same best supporters.
 *
 * It is an optional accelerator: relaxed.py uses it when it was compiled (pip builds it
 * when a C compiler is there) and the task's costs are integers, else its own Python loop,
 * which gives identical results (tests/planning/test_explore_c.py checks both on the same
 * states). Only the standard CPython API is used.
 *
 * Order: the Python loop settles facts by increasing cost from one last-in first-out
 * stack per cost; here one binary heap ordered by (cost, latest push first) pops the same
 * sequence. Costs are int64; a sum over 2^62 is reported as OverflowError and the caller
 * falls back to Python's unbounded integers. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define COST_INF INT64_MAX
#define COST_LIMIT ((int64_t)1 << 62)

typedef struct {
    int64_t cost;
    int64_t seq;
    int32_t fact;
} Entry;

typedef struct {
    PyObject_HEAD
    Py_ssize_t n_facts, n_groups, n_no_pre;
    int32_t *pre_start, *pre_of;  /* facts -> groups with that precondition (CSR) */
    int32_t *add_start, *adds;    /* groups -> added facts (CSR) */
    int32_t *grp_start, *grp_pre; /* groups -> their preconditions, ascending (CSR) */
    int32_t *n_pre, *no_pre;
    int64_t *op_cost;
    /* scratch, reused by every run */
    int32_t *unsat, *supporter, *fired;
    int64_t *acc, *cost;
    Entry *heap;
    Py_ssize_t heap_cap;
    unsigned char *marked, *used; /* relaxed plan extraction */
    int32_t *stack;
    /* preferred operators: group owners (-1: an axiom), facts -> groups adding them (CSR),
     * the groups applicable in the last explored state (fired[0..n_applicable)) */
    int32_t *owner, *adder_start, *adders;
    unsigned char *applicable, *op_seen;
    Py_ssize_t n_ops, n_applicable;
    PyObject *inf;
} Explorer;

static int heap_push(Explorer *e, Py_ssize_t *size, int64_t cost, int64_t seq, int32_t fact) {
    if (*size == e->heap_cap) {
        Py_ssize_t cap = e->heap_cap * 2;
        Entry *grown = PyMem_Realloc(e->heap, (size_t)cap * sizeof(Entry));
        if (grown == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        e->heap = grown;
        e->heap_cap = cap;
    }
    Entry *h = e->heap;
    Py_ssize_t i = (*size)++;
    Entry item = {cost, seq, fact};
    while (i > 0) {  /* sift up: smaller cost first; on equal cost the larger seq */
        Py_ssize_t parent = (i - 1) / 2;
        Entry p = h[parent];
        if (p.cost < item.cost || (p.cost == item.cost && p.seq > item.seq))
            break;
        h[i] = p;
        i = parent;
    }
    h[i] = item;
    return 0;
}

static Entry heap_pop(Explorer *e, Py_ssize_t *size) {
    Entry *h = e->heap;
    Entry top = h[0];
    Entry last = h[--(*size)];
    Py_ssize_t n = *size, i = 0;
    for (;;) {  /* sift down */
        Py_ssize_t child = 2 * i + 1;
        if (child >= n)
            break;
        if (child + 1 < n && (h[child + 1].cost < h[child].cost ||
                              (h[child + 1].cost == h[child].cost && h[child + 1].seq > h[child].seq)))
            child++;
        if (last.cost < h[child].cost || (last.cost == h[child].cost && last.seq > h[child].seq))
            break;
        h[i] = h[child];
        i = child;
    }
    if (n > 0)
        h[i] = last;
    return top;
}

/* A list of lists of ints into CSR arrays; -1 with an exception set on bad input. */
static int to_csr(PyObject *lists, Py_ssize_t count, Py_ssize_t bound, int32_t **start, int32_t **items) {
    PyObject *seq = PySequence_Fast(lists, "expected a sequence of sequences");
    if (seq == NULL)
        return -1;
    if (PySequence_Fast_GET_SIZE(seq) != count) {
        Py_DECREF(seq);
        PyErr_Format(PyExc_ValueError, "expected %zd sequences", count);
        return -1;
    }
    Py_ssize_t total = 0;
    for (Py_ssize_t i = 0; i < count; i++) {
        Py_ssize_t k = PyObject_Length(PySequence_Fast_GET_ITEM(seq, i));
        if (k < 0) {
            Py_DECREF(seq);
            return -1;
        }
        total += k;
    }
    *start = PyMem_Calloc((size_t)count + 1, sizeof(int32_t));
    *items = PyMem_Calloc((size_t)total + 1, sizeof(int32_t));
    if (*start == NULL || *items == NULL) {
        Py_DECREF(seq);
        PyErr_NoMemory();
        return -1;
    }
    Py_ssize_t at = 0;
    for (Py_ssize_t i = 0; i < count; i++) {
        (*start)[i] = (int32_t)at;
        PyObject *inner = PySequence_Fast(PySequence_Fast_GET_ITEM(seq, i), "expected a sequence");
        if (inner == NULL) {
            Py_DECREF(seq);
            return -1;
        }
        for (Py_ssize_t j = 0; j < PySequence_Fast_GET_SIZE(inner); j++) {
            long v = PyLong_AsLong(PySequence_Fast_GET_ITEM(inner, j));
            if (v == -1 && PyErr_Occurred()) {
                Py_DECREF(inner);
                Py_DECREF(seq);
                return -1;
            }
            if (v < 0 || v >= bound) {
                Py_DECREF(inner);
                Py_DECREF(seq);
                PyErr_Format(PyExc_ValueError, "index %ld outside 0..%zd", v, bound - 1);
                return -1;
            }
            (*items)[at++] = (int32_t)v;
        }
        Py_DECREF(inner);
    }
    (*start)[count] = (int32_t)at;
    Py_DECREF(seq);
    return 0;
}

static void Explorer_dealloc(Explorer *e) {
    PyMem_Free(e->pre_start); PyMem_Free(e->pre_of);
    PyMem_Free(e->add_start); PyMem_Free(e->adds);
    PyMem_Free(e->n_pre); PyMem_Free(e->no_pre); PyMem_Free(e->op_cost);
    PyMem_Free(e->unsat); PyMem_Free(e->supporter); PyMem_Free(e->fired);
    PyMem_Free(e->acc); PyMem_Free(e->cost); PyMem_Free(e->heap);
    PyMem_Free(e->grp_start); PyMem_Free(e->grp_pre);
    PyMem_Free(e->marked); PyMem_Free(e->used); PyMem_Free(e->stack);
    PyMem_Free(e->owner); PyMem_Free(e->adder_start); PyMem_Free(e->adders);
    PyMem_Free(e->applicable); PyMem_Free(e->op_seen);
    Py_XDECREF(e->inf);
    Py_TYPE(e)->tp_free((PyObject *)e);
}

static int init_owners(Explorer *e, PyObject *owner);

/* Explorer(pre_of, add, op_cost, owner=None): pre_of[f] lists the groups with precondition
 * f, add[o] the facts group o adds, op_cost[o] its (integer) cost, owner[o] its operator
 * (-1 for an axiom; needed for plan(..., preferred=True)). */
static int Explorer_init(Explorer *e, PyObject *args, PyObject *kwds) {
    PyObject *pre_of, *add, *op_cost, *owner = Py_None;
    static char *kwlist[] = {"pre_of", "add", "op_cost", "owner", NULL};
    if (!PyArg_ParseTupleAndKeywords(args, kwds, "OOO|O", kwlist, &pre_of, &add, &op_cost,
                                     &owner))
        return -1;
    if (e->pre_start != NULL) {
        PyErr_SetString(PyExc_RuntimeError, "Explorer is already initialized");
        return -1;
    }
    Py_ssize_t nf = PyObject_Length(pre_of), ng = PyObject_Length(add);
    if (nf < 0 || ng < 0)
        return -1;
    if (nf >= INT32_MAX || ng >= INT32_MAX) {
        PyErr_SetString(PyExc_OverflowError, "too many facts or groups");
        return -1;
    }
    e->n_facts = nf;
    e->n_groups = ng;
    if (to_csr(pre_of, nf, ng, &e->pre_start, &e->pre_of) < 0 ||
        to_csr(add, ng, nf, &e->add_start, &e->adds) < 0)
        return -1;
    size_t g = (size_t)ng + 1, f = (size_t)nf + 1;
    e->n_pre = PyMem_Calloc(g, sizeof(int32_t));
    e->no_pre = PyMem_Calloc(g, sizeof(int32_t));
    e->op_cost = PyMem_Calloc(g, sizeof(int64_t));
    e->unsat = PyMem_Calloc(g, sizeof(int32_t));
    e->fired = PyMem_Calloc(g, sizeof(int32_t));
    e->acc = PyMem_Calloc(g, sizeof(int64_t));
    e->supporter = PyMem_Calloc(f, sizeof(int32_t));
    e->cost = PyMem_Calloc(f, sizeof(int64_t));
    e->heap_cap = 1024;
    e->heap = PyMem_Malloc((size_t)e->heap_cap * sizeof(Entry));
    e->inf = PyFloat_FromDouble(Py_HUGE_VAL);
    if (!e->n_pre || !e->no_pre || !e->op_cost || !e->unsat || !e->fired || !e->acc ||
        !e->supporter || !e->cost || !e->heap || !e->inf) {
        PyErr_NoMemory();
        return -1;
    }
    for (Py_ssize_t i = 0; i < e->pre_start[nf]; i++)
        e->n_pre[e->pre_of[i]]++;
    /* the transpose of pre_of: each group's preconditions in ascending fact order */
    size_t total_pre = (size_t)e->pre_start[nf];
    e->grp_start = PyMem_Calloc(g, sizeof(int32_t));
    e->grp_pre = PyMem_Calloc(total_pre + 1, sizeof(int32_t));
    e->marked = PyMem_Calloc(f, 1);
    e->used = PyMem_Calloc(g, 1);
    e->stack = PyMem_Calloc(f + total_pre, sizeof(int32_t));
    if (!e->grp_start || !e->grp_pre || !e->marked || !e->used || !e->stack) {
        PyErr_NoMemory();
        return -1;
    }
    for (Py_ssize_t o = 0, at = 0; o < ng; o++) {
        e->grp_start[o] = (int32_t)at;
        at += e->n_pre[o];
    }
    e->grp_start[ng] = (int32_t)total_pre;
    memcpy(e->unsat, e->grp_start, (size_t)ng * sizeof(int32_t));  /* fill positions */
    for (Py_ssize_t fact = 0; fact < nf; fact++)
        for (int32_t k = e->pre_start[fact]; k < e->pre_start[fact + 1]; k++)
            e->grp_pre[e->unsat[e->pre_of[k]]++] = (int32_t)fact;
    for (Py_ssize_t o = 0; o < ng; o++)
        if (e->n_pre[o] == 0)
            e->no_pre[e->n_no_pre++] = (int32_t)o;
    PyObject *costs = PySequence_Fast(op_cost, "op_cost must be a sequence");
    if (costs == NULL)
        return -1;
    if (PySequence_Fast_GET_SIZE(costs) != ng) {
        Py_DECREF(costs);
        PyErr_SetString(PyExc_ValueError, "op_cost must have one cost per group");
        return -1;
    }
    for (Py_ssize_t o = 0; o < ng; o++) {
        long long c = PyLong_AsLongLong(PySequence_Fast_GET_ITEM(costs, o));
        if (c == -1 && PyErr_Occurred()) {
            Py_DECREF(costs);
            return -1;
        }
        if (c < 0 || c > ((int64_t)1 << 40)) {
            Py_DECREF(costs);
            PyErr_Format(PyExc_OverflowError, "group cost %lld outside 0..2^40", c);
            return -1;
        }
        e->op_cost[o] = c;
    }
    Py_DECREF(costs);
    return owner == Py_None ? 0 : init_owners(e, owner);
}

/* The owners of the groups and, per fact, the groups adding it (ascending). */
static int init_owners(Explorer *e, PyObject *owner) {
    const Py_ssize_t ng = e->n_groups, nf = e->n_facts;
    PyObject *seq = PySequence_Fast(owner, "owner must be a sequence");
    if (seq == NULL)
        return -1;
    if (PySequence_Fast_GET_SIZE(seq) != ng) {
        Py_DECREF(seq);
        PyErr_SetString(PyExc_ValueError, "owner must have one operator index per group");
        return -1;
    }
    e->owner = PyMem_Calloc((size_t)ng + 1, sizeof(int32_t));
    if (e->owner == NULL) {
        Py_DECREF(seq);
        PyErr_NoMemory();
        return -1;
    }
    for (Py_ssize_t o = 0; o < ng; o++) {
        long v = PyLong_AsLong(PySequence_Fast_GET_ITEM(seq, o));
        if ((v == -1 && PyErr_Occurred()) || v < -1 || v >= INT32_MAX) {
            Py_DECREF(seq);
            if (!PyErr_Occurred())
                PyErr_Format(PyExc_ValueError, "owner %ld outside -1..2^31-2", v);
            return -1;
        }
        e->owner[o] = (int32_t)v;
        if (v + 1 > e->n_ops)
            e->n_ops = v + 1;
    }
    Py_DECREF(seq);
    size_t total = (size_t)e->add_start[ng];
    e->adder_start = PyMem_Calloc((size_t)nf + 1, sizeof(int32_t));
    e->adders = PyMem_Calloc(total + 1, sizeof(int32_t));
    e->applicable = PyMem_Calloc((size_t)ng + 1, 1);
    e->op_seen = PyMem_Calloc((size_t)e->n_ops + 1, 1);
    int32_t *fill = PyMem_Calloc((size_t)nf + 1, sizeof(int32_t));
    if (!e->adder_start || !e->adders || !e->applicable || !e->op_seen || !fill) {
        PyMem_Free(fill);
        PyErr_NoMemory();
        return -1;
    }
    for (Py_ssize_t k = 0; k < (Py_ssize_t)total; k++)
        e->adder_start[e->adds[k] + 1]++;
    for (Py_ssize_t f = 0; f < nf; f++)
        e->adder_start[f + 1] += e->adder_start[f];
    memcpy(fill, e->adder_start, (size_t)nf * sizeof(int32_t));
    for (Py_ssize_t o = 0; o < ng; o++)
        for (int32_t k = e->add_start[o]; k < e->add_start[o + 1]; k++)
            e->adders[fill[e->adds[k]]++] = (int32_t)o;
    PyMem_Free(fill);
    return 0;
}

/* The exploration from a state into e->cost and e->supporter; -1 with an exception set. */
static int explore(Explorer *e, const Py_buffer *state, int additive, const Py_buffer *goal,
                   Py_ssize_t remaining) {
    const Py_ssize_t nf = e->n_facts;
    if (goal->len < nf || state->len > (nf + 7) / 8) {
        PyErr_SetString(PyExc_ValueError, "state or is_goal does not match the relaxed task");
        return -1;
    }
    int32_t *unsat = e->unsat, *supporter = e->supporter, *fired = e->fired;
    int64_t *acc = e->acc, *cost = e->cost;
    const int32_t *pre_start = e->pre_start, *pre_of = e->pre_of;
    const int32_t *add_start = e->add_start, *adds = e->adds;
    const int64_t *op_cost = e->op_cost;
    const unsigned char *is_goal = goal->buf, *bytes = state->buf;
    memcpy(unsat, e->n_pre, (size_t)e->n_groups * sizeof(int32_t));
    memset(acc, 0, (size_t)e->n_groups * sizeof(int64_t));
    for (Py_ssize_t f = 0; f < nf; f++) {
        cost[f] = COST_INF;
        supporter[f] = -1;
    }
    /* cost 0: the state's facts, in index order; a group whose preconditions all hold
     * fires at its cost (groups without preconditions first) */
    Py_ssize_t n_fired = e->n_no_pre;
    memcpy(fired, e->no_pre, (size_t)n_fired * sizeof(int32_t));
    for (Py_ssize_t byte = 0; byte < state->len; byte++) {
        unsigned int b = bytes[byte];
        while (b) {
            Py_ssize_t f = byte * 8 + __builtin_ctz(b);
            b &= b - 1;
            if (f >= nf) {
                PyErr_SetString(PyExc_ValueError, "state has a fact outside the relaxed task");
                return -1;
            }
            cost[f] = 0;
            for (int32_t k = pre_start[f]; k < pre_start[f + 1]; k++) {
                int32_t o = pre_of[k];
                if (--unsat[o] == 0)
                    fired[n_fired++] = o;
            }
        }
    }
    e->n_applicable = n_fired;
    if (remaining == 0)
        return 0;
    Py_ssize_t size = 0;
    int64_t seq = 0;
    for (Py_ssize_t i = 0; i < n_fired; i++) {
        int32_t o = fired[i];
        int64_t c = op_cost[o];
        for (int32_t k = add_start[o]; k < add_start[o + 1]; k++) {
            int32_t a = adds[k];
            if (c < cost[a]) {
                cost[a] = c;
                supporter[a] = o;
                if (heap_push(e, &size, c, seq++, a) < 0)
                    return -1;
            }
        }
    }
    while (size > 0) {
        Entry top = heap_pop(e, &size);
        int32_t f = top.fact;
        int64_t c = top.cost;
        if (cost[f] != c)
            continue;
        if (is_goal[f] && --remaining == 0)
            break;
        for (int32_t k = pre_start[f]; k < pre_start[f + 1]; k++) {
            int32_t o = pre_of[k];
            int32_t u = --unsat[o];
            int64_t nc;
            if (additive) {
                acc[o] += c;
                if (u)
                    continue;
                nc = acc[o] + op_cost[o];
            } else {
                if (u)
                    continue;
                nc = c + op_cost[o];
            }
            if (nc > COST_LIMIT) {
                PyErr_SetString(PyExc_OverflowError, "relaxed cost over 2^62");
                return -1;
            }
            for (int32_t j = add_start[o]; j < add_start[o + 1]; j++) {
                int32_t a = adds[j];
                if (nc < cost[a]) {
                    cost[a] = nc;
                    supporter[a] = o;
                    if (heap_push(e, &size, nc, seq++, a) < 0)
                        return -1;
                }
            }
        }
    }
    return 0;
}

/* run(state, additive, is_goal, remaining) -> (cost, supporter): see Explorer_methods. */
static PyObject *Explorer_run(Explorer *e, PyObject *args) {
    Py_buffer state, goal;
    int additive;
    Py_ssize_t remaining;
    if (!PyArg_ParseTuple(args, "y*py*n", &state, &additive, &goal, &remaining))
        return NULL;
    PyObject *result = NULL, *costs = NULL, *sups = NULL;
    const Py_ssize_t nf = e->n_facts;
    if (explore(e, &state, additive, &goal, remaining) < 0)
        goto done;
    costs = PyList_New(nf);
    sups = PyList_New(nf);
    if (costs == NULL || sups == NULL)
        goto done;
    for (Py_ssize_t f = 0; f < nf; f++) {
        PyObject *c, *s = PyLong_FromLong(e->supporter[f]);
        if (e->cost[f] == COST_INF) {
            Py_INCREF(e->inf);
            c = e->inf;
        } else {
            c = PyLong_FromLongLong(e->cost[f]);
        }
        if (c == NULL || s == NULL) {
            Py_XDECREF(c);
            Py_XDECREF(s);
            goto done;
        }
        PyList_SET_ITEM(costs, f, c);
        PyList_SET_ITEM(sups, f, s);
    }
    result = PyTuple_Pack(2, costs, sups);
done:
    Py_XDECREF(costs);
    Py_XDECREF(sups);
    PyBuffer_Release(&state);
    PyBuffer_Release(&goal);
    return result;
}

static int append_int(PyObject *list, long v) {
    PyObject *item = PyLong_FromLong(v);
    if (item == NULL)
        return -1;
    int rc = PyList_Append(list, item);
    Py_DECREF(item);
    return rc;
}

/* The relaxed plan of the h^add best supporters from the goal facts back (as hff.py's
 * Python extraction): facts popped last-in first-out, each supporter taken once. */
static PyObject *extract(Explorer *e, PyObject *goals) {
    const int64_t *cost = e->cost;
    const int32_t *supporter = e->supporter, *grp_start = e->grp_start, *grp_pre = e->grp_pre;
    int32_t *stack = e->stack;
    Py_ssize_t top = 0, n_goals = PyTuple_GET_SIZE(goals);
    if (n_goals > e->n_facts) {
        PyErr_SetString(PyExc_ValueError, "more goal facts than facts");
        return NULL;
    }
    for (Py_ssize_t i = 0; i < n_goals; i++) {
        long g = PyLong_AsLong(PyTuple_GET_ITEM(goals, i));
        if (g == -1 && PyErr_Occurred())
            return NULL;
        if (g < 0 || g >= e->n_facts) {
            PyErr_Format(PyExc_ValueError, "goal fact %ld outside 0..%zd", g, e->n_facts - 1);
            return NULL;
        }
        if (cost[g] == COST_INF)
            Py_RETURN_NONE;
        if (cost[g] > 0 || supporter[g] >= 0)
            stack[top++] = (int32_t)g;
    }
    memset(e->marked, 0, (size_t)e->n_facts);
    memset(e->used, 0, (size_t)e->n_groups);
    PyObject *chosen = PyList_New(0), *subgoals = PyList_New(0);
    if (chosen == NULL || subgoals == NULL)
        goto fail;
    while (top > 0) {
        int32_t f = stack[--top];
        if (e->marked[f])
            continue;
        e->marked[f] = 1;
        int32_t o = supporter[f];
        if (o < 0)
            continue;
        int first = 1;
        for (int32_t k = grp_start[o]; k < grp_start[o + 1]; k++)
            if (cost[grp_pre[k]] > 0) {
                first = 0;
                break;
            }
        if (first && append_int(subgoals, f) < 0)
            goto fail;
        if (e->used[o])
            continue;
        e->used[o] = 1;
        if (append_int(chosen, o) < 0)
            goto fail;
        for (int32_t k = grp_start[o]; k < grp_start[o + 1]; k++) {
            int32_t p = grp_pre[k];
            if (!e->marked[p] && (cost[p] > 0 || supporter[p] >= 0))
                stack[top++] = p;
        }
    }
    PyObject *result = PyTuple_Pack(2, chosen, subgoals);
    Py_DECREF(chosen);
    Py_DECREF(subgoals);
    return result;
fail:
    Py_XDECREF(chosen);
    Py_XDECREF(subgoals);
    return NULL;
}

/* Appends to out the owner of each group that is applicable in the explored state and
 * whose owner is not in out yet (op_seen marks them; the caller clears it). */
static int add_owner(Explorer *e, PyObject *out, int32_t g) {
    int32_t o = e->owner[g];
    if (o < 0 || !e->applicable[g] || e->op_seen[o])
        return 0;
    e->op_seen[o] = 1;
    return append_int(out, o);
}

static void clear_seen(Explorer *e, PyObject *ops) {
    for (Py_ssize_t i = 0; i < PyList_GET_SIZE(ops); i++)
        e->op_seen[PyLong_AsLong(PyList_GET_ITEM(ops, i))] = 0;
}

/* (operators of the relaxed plan's groups applicable in the state, FF's helpful actions:
 * operators of applicable groups adding a first subgoal), as operator indices. */
static PyObject *preferred(Explorer *e, PyObject *chosen, PyObject *subgoals) {
    for (Py_ssize_t i = 0; i < e->n_applicable; i++)
        e->applicable[e->fired[i]] = 1;
    PyObject *plan_ops = PyList_New(0), *helpful = PyList_New(0), *result = NULL;
    if (plan_ops == NULL || helpful == NULL)
        goto done;
    for (Py_ssize_t i = 0; i < PyList_GET_SIZE(chosen); i++)
        if (add_owner(e, plan_ops, (int32_t)PyLong_AsLong(PyList_GET_ITEM(chosen, i))) < 0)
            goto done;
    clear_seen(e, plan_ops);
    for (Py_ssize_t i = 0; i < PyList_GET_SIZE(subgoals); i++) {
        long f = PyLong_AsLong(PyList_GET_ITEM(subgoals, i));
        for (int32_t k = e->adder_start[f]; k < e->adder_start[f + 1]; k++)
            if (add_owner(e, helpful, e->adders[k]) < 0) {
                clear_seen(e, helpful);
                goto done;
            }
    }
    clear_seen(e, helpful);
    result = PyTuple_Pack(2, plan_ops, helpful);
done:
    for (Py_ssize_t i = 0; i < e->n_applicable; i++)
        e->applicable[e->fired[i]] = 0;
    Py_XDECREF(plan_ops);
    Py_XDECREF(helpful);
    return result;
}

/* plan(state, is_goal, remaining, goals, preferred=False): see Explorer_methods. */
static PyObject *Explorer_plan(Explorer *e, PyObject *args) {
    Py_buffer state, goal;
    Py_ssize_t remaining;
    int want_preferred = 0;
    PyObject *goals, *result = NULL;
    if (!PyArg_ParseTuple(args, "y*y*nO!|p", &state, &goal, &remaining, &PyTuple_Type, &goals,
                          &want_preferred))
        return NULL;
    if (want_preferred && e->owner == NULL)
        PyErr_SetString(PyExc_ValueError, "preferred operators need the groups' owners");
    else if (explore(e, &state, 1, &goal, remaining) == 0)
        result = extract(e, goals);
    if (result != NULL && result != Py_None && want_preferred) {
        PyObject *ops = preferred(e, PyTuple_GET_ITEM(result, 0), PyTuple_GET_ITEM(result, 1));
        PyObject *both = ops == NULL ? NULL : PyTuple_Pack(4, PyTuple_GET_ITEM(result, 0),
                                                            PyTuple_GET_ITEM(result, 1),
                                                            PyTuple_GET_ITEM(ops, 0),
                                                            PyTuple_GET_ITEM(ops, 1));
        Py_XDECREF(ops);
        Py_DECREF(result);
        result = both;
    }
    PyBuffer_Release(&state);
    PyBuffer_Release(&goal);
    return result;
}

static PyMethodDef Explorer_methods[] = {
    {"run", (PyCFunction)Explorer_run, METH_VARARGS,
     "run(state, additive, is_goal, remaining) -> (cost, supporter): state as little-endian "
     "bytes of the extended state, is_goal as bytes (1 per goal fact), remaining the number "
     "of goal facts not in the state (-1: explore everything)."},
    {"plan", (PyCFunction)Explorer_plan, METH_VARARGS,
     "plan(state, is_goal, remaining, goals) -> (groups, subgoals) or None: the h^add "
     "exploration as run(state, True, is_goal, remaining), then the relaxed plan of its best "
     "supporters from the facts of the tuple goals (None: a goal fact is unreachable) and its "
     "first subgoals (facts whose supporter's preconditions all cost 0); with preferred=True "
     "also the operator indices of the relaxed plan's groups applicable in the state and "
     "those of the applicable groups adding a first subgoal (FF's helpful actions)."},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject ExplorerType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tooluse.planning.heuristics._explore.Explorer",
    .tp_doc = "The relaxed exploration of a relaxed task, in C.",
    .tp_basicsize = sizeof(Explorer),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)Explorer_init,
    .tp_dealloc = (destructor)Explorer_dealloc,
    .tp_methods = Explorer_methods,
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT,
    .m_name = "_explore",
    .m_doc = "The relaxed exploration in C (see relaxed.py).",
    .m_size = -1,
};

PyMODINIT_FUNC PyInit__explore(void) {
    if (PyType_Ready(&ExplorerType) < 0)
        return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m == NULL)
        return NULL;
    Py_INCREF(&ExplorerType);
    if (PyModule_AddObject(m, "Explorer", (PyObject *)&ExplorerType) < 0) {
        Py_DECREF(&ExplorerType);
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
