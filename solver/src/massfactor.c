#include "massfactor.h"
#include <math.h>
#include <string.h>

struct wsMassFactor {
    int n;
    int *perm;  /* new -> old */
    int *first; /* first column of row i of L (new numbering) */
    long *off;  /* L[off[i] + j] is L_ij for first[i] <= j <= i */
    double *L;  /* envelope, row by row */
    double *invDiag;
    double *work; /* 3 n, permuted right-hand sides */
    long entries;
};

/* Node graph of the elements: CSR adjacency without the diagonal, each list
 * sorted ascending. */
static void buildGraph(int n, int ne, const int *start, const int *local, int **adjStart, int **adj)
{
    int *nStart = wsAlloc((size_t)n + 1, sizeof(int));
    for (int e = 0; e < ne; ++e)
        for (int a = start[e]; a < start[e + 1]; ++a) nStart[local[a] + 1]++;
    for (int j = 0; j < n; ++j) nStart[j + 1] += nStart[j];
    int *nElem = wsAlloc((size_t)nStart[n], sizeof(int)), *fill = wsAlloc((size_t)n, sizeof(int));
    for (int e = 0; e < ne; ++e)
        for (int a = start[e]; a < start[e + 1]; ++a) {
            int j = local[a];
            nElem[nStart[j] + fill[j]++] = e;
        }
    /* two passes: count, then fill; a marker array removes duplicates */
    int *mark = wsAlloc((size_t)n, sizeof(int));
    for (int j = 0; j < n; ++j) mark[j] = -1;
    int *as = wsAlloc((size_t)n + 1, sizeof(int));
    for (int pass = 0; pass < 2; ++pass) {
        int *ad = pass ? wsAlloc((size_t)as[n] + 1, sizeof(int)) : NULL;
        for (int j = 0; j < n; ++j) mark[j] = -1;
        for (int j = 0; j < n; ++j) {
            int cnt = 0;
            for (int q = nStart[j]; q < nStart[j + 1]; ++q) {
                int e = nElem[q];
                for (int a = start[e]; a < start[e + 1]; ++a) {
                    int k = local[a];
                    if (k == j || mark[k] == j) continue;
                    mark[k] = j;
                    if (pass) ad[as[j] + cnt] = k;
                    ++cnt;
                }
            }
            if (!pass)
                as[j + 1] = as[j] + cnt;
            else {
                /* insertion sort: the lists are short */
                int *l = ad + as[j];
                for (int x = 1; x < cnt; ++x) {
                    int v = l[x], y = x - 1;
                    while (y >= 0 && l[y] > v) {
                        l[y + 1] = l[y];
                        --y;
                    }
                    l[y + 1] = v;
                }
            }
        }
        if (pass) *adj = ad;
    }
    *adjStart = as;
    wsFree(nStart);
    wsFree(nElem);
    wsFree(fill);
    wsFree(mark);
}

/* Breadth-first level structure from root over the unnumbered nodes of its
 * component (the order array receives the nodes level by level, neighbours by
 * increasing degree, ties by number). Returns the count; *depth the number of
 * levels, *lastStart where the last level begins. */
static int bfs(int root, const int *as, const int *adj, const int *numbered, int *level, int *order, int *depth,
               int *lastStart)
{
    int head = 0, tail = 0;
    order[tail++] = root;
    level[root] = 0;
    int d = 0, ls = 0;
    while (head < tail) {
        int v = order[head++];
        if (level[v] > d) {
            d = level[v];
            ls = head - 1;
        }
        int t0 = tail;
        for (int q = as[v]; q < as[v + 1]; ++q) {
            int k = adj[q];
            if (numbered[k] || level[k] >= 0) continue;
            level[k] = level[v] + 1;
            order[tail++] = k;
        }
        /* stable insertion sort of the new ones by degree */
        for (int x = t0 + 1; x < tail; ++x) {
            int v2 = order[x], dv = as[v2 + 1] - as[v2], y = x - 1;
            while (y >= t0 && (as[order[y] + 1] - as[order[y]]) > dv) {
                order[y + 1] = order[y];
                --y;
            }
            order[y + 1] = v2;
        }
    }
    *depth = d;
    *lastStart = ls;
    return tail;
}

/* Reverse Cuthill-McKee ordering, component by component, each started from
 * a pseudo-peripheral node (George & Liu). perm: new -> old. */
static void rcm(int n, const int *as, const int *adj, int *perm)
{
    int *numbered = wsAlloc((size_t)n, sizeof(int)), *level = wsAlloc((size_t)n, sizeof(int));
    int *order = wsAlloc((size_t)n, sizeof(int));
    int count = 0, next = 0, maxDeg = 0;
    for (int j = 0; j < n; ++j) {
        level[j] = -1;
        if (as[j + 1] - as[j] > maxDeg) maxDeg = as[j + 1] - as[j];
    }
    /* nodes by increasing degree, ties by number (counting sort): the
     * components start from their first unnumbered node in this order */
    int *byDeg = wsAlloc((size_t)n, sizeof(int)), *cnt0 = wsAlloc((size_t)maxDeg + 2, sizeof(int));
    for (int j = 0; j < n; ++j) cnt0[as[j + 1] - as[j] + 1]++;
    for (int d = 0; d <= maxDeg; ++d) cnt0[d + 1] += cnt0[d];
    for (int j = 0; j < n; ++j) byDeg[cnt0[as[j + 1] - as[j]]++] = j;
    wsFree(cnt0);
    for (;;) {
        while (next < n && numbered[byDeg[next]]) ++next;
        if (next == n) break;
        int root = byDeg[next];
        int depth, ls, cnt;
        for (int it = 0; it < 20; ++it) {
            cnt = bfs(root, as, adj, numbered, level, order, &depth, &ls);
            /* the last level's node of least degree */
            int cand = order[ls];
            for (int x = ls + 1; x < cnt; ++x) {
                int v = order[x];
                if (as[v + 1] - as[v] < as[cand + 1] - as[cand]) cand = v;
            }
            for (int x = 0; x < cnt; ++x) level[order[x]] = -1;
            int d2, ls2;
            int c2 = bfs(cand, as, adj, numbered, level, order, &d2, &ls2);
            for (int x = 0; x < c2; ++x) level[order[x]] = -1;
            if (d2 <= depth) break;
            root = cand;
        }
        cnt = bfs(root, as, adj, numbered, level, order, &depth, &ls);
        for (int x = 0; x < cnt; ++x) {
            level[order[x]] = -1;
            numbered[order[x]] = 1;
            perm[count + x] = order[x];
        }
        count += cnt;
    }
    /* reverse */
    for (int i = 0, j = n - 1; i < j; ++i, --j) {
        int t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    wsFree(numbered);
    wsFree(level);
    wsFree(order);
    wsFree(byDeg);
}

wsMassFactor *wsMassFactor_Build(int n, const double *mass, int ne, const int *start, const int *pairStart,
                                 const int *pairLocal, const double *pairW, const int *nodeStart, const int *nodeList,
                                 const double *mu, double maxEntries, wsMassFactorStatus *status)
{
    *status = ws_mfOk;
    if (n <= 0) return NULL;
    int *as, *adj;
    buildGraph(n, ne, nodeStart, nodeList, &as, &adj);
    wsMassFactor *f = wsAlloc(1, sizeof(wsMassFactor));
    f->n = n;
    f->perm = wsAlloc((size_t)n, sizeof(int));
    rcm(n, as, adj, f->perm);
    int *iperm = wsAlloc((size_t)n, sizeof(int));
    for (int i = 0; i < n; ++i) iperm[f->perm[i]] = i;
    /* envelope: row i holds columns first[i] .. i */
    f->first = wsAlloc((size_t)n, sizeof(int));
    f->off = wsAlloc((size_t)n, sizeof(long));
    long total = 0;
    for (int i = 0; i < n; ++i) {
        int old = f->perm[i], fi = i;
        for (int q = as[old]; q < as[old + 1]; ++q)
            if (iperm[adj[q]] < fi) fi = iperm[adj[q]];
        f->first[i] = fi;
        f->off[i] = total - fi;
        total += i - fi + 1;
    }
    wsFree(as);
    wsFree(adj);
    f->entries = total;
    if ((double)total > maxEntries) {
        *status = ws_mfTooLarge;
        wsFree(iperm);
        wsMassFactor_Free(f);
        return NULL;
    }
    double *L = f->L = wsAlloc((size_t)total, sizeof(double));
    /* assemble the lower triangle: element e adds mu_e (delta_st - 1/n_e)
     * w_s w_t to the local nodes of every pair of its points (s, t) */
    for (int i = 0; i < n; ++i) L[f->off[i] + i] = mass[f->perm[i]];
    for (int e = 0; e < ne; ++e) {
        int a0 = start[e], a1 = start[e + 1];
        double c = mu[e] / (double)(a1 - a0);
        for (int s = a0; s < a1; ++s)
            for (int r = pairStart[s]; r < pairStart[s + 1]; ++r) {
                int p = iperm[pairLocal[r]];
                for (int t = a0; t < a1; ++t)
                    for (int u = pairStart[t]; u < pairStart[t + 1]; ++u) {
                        int q = iperm[pairLocal[u]];
                        if (q > p) continue;
                        L[f->off[p] + q] += pairW[r] * pairW[u] * ((s == t ? mu[e] : 0.0) - c);
                    }
            }
    }
    wsFree(iperm);
    /* row-oriented envelope Cholesky */
    f->invDiag = wsAlloc((size_t)n, sizeof(double));
    for (int i = 0; i < n; ++i) {
        int fi = f->first[i];
        long oi = f->off[i];
        for (int j = fi; j < i; ++j) {
            int fj = f->first[j], k0 = fi > fj ? fi : fj;
            long oj = f->off[j];
            double s = L[oi + j];
            for (int k = k0; k < j; ++k) s -= L[oi + k] * L[oj + k];
            L[oi + j] = s * f->invDiag[j];
        }
        double aii = L[oi + i], d = aii;
        for (int k = fi; k < i; ++k) d -= L[oi + k] * L[oi + k];
        /* a pivot below 1e-10 of its diagonal: numerically singular (a real
         * model's condition number is about the largest mass scale) */
        if (!(d > 1e-10 * aii) || !isfinite(d)) {
            *status = ws_mfPivot;
            wsMassFactor_Free(f);
            return NULL;
        }
        L[oi + i] = sqrt(d);
        f->invDiag[i] = 1.0 / L[oi + i];
    }
    f->work = wsAlloc(3 * (size_t)n, sizeof(double));
    return f;
}

void wsMassFactor_Solve(wsMassFactor *f, double *b)
{
    int n = f->n;
    const double *L = f->L;
    double *y = f->work;
    for (int i = 0; i < n; ++i) memcpy(y + 3 * i, b + 3 * f->perm[i], 3 * sizeof(double));
    /* L y = b, row by row, two rows at a time: each row's sum is one chain of
     * dependent subtractions, and two chains run side by side. Row i+1's
     * terms in y_k, k < i, are taken alongside row i's, in the same order as
     * alone, and its term in y_i last, once y_i is known */
    int i0 = 0;
    for (; i0 + 1 < n; i0 += 2) {
        int i = i0, j = i0 + 1, fi = f->first[i], fj = f->first[j];
        long oi = f->off[i], oj = f->off[j];
        int c = fi > fj ? fi : fj;
        if (c > i) c = i;
        double s0 = y[3 * i], s1 = y[3 * i + 1], s2 = y[3 * i + 2];
        double t0 = y[3 * j], t1 = y[3 * j + 1], t2 = y[3 * j + 2];
        for (int k = fi; k < c; ++k) {
            double l = L[oi + k];
            s0 -= l * y[3 * k];
            s1 -= l * y[3 * k + 1];
            s2 -= l * y[3 * k + 2];
        }
        for (int k = fj; k < c; ++k) {
            double l = L[oj + k];
            t0 -= l * y[3 * k];
            t1 -= l * y[3 * k + 1];
            t2 -= l * y[3 * k + 2];
        }
        for (int k = c; k < i; ++k) {
            double l = L[oi + k], lj = L[oj + k], y0 = y[3 * k], y1 = y[3 * k + 1], y2 = y[3 * k + 2];
            s0 -= l * y0;
            s1 -= l * y1;
            s2 -= l * y2;
            t0 -= lj * y0;
            t1 -= lj * y1;
            t2 -= lj * y2;
        }
        double id = f->invDiag[i];
        y[3 * i] = s0 * id;
        y[3 * i + 1] = s1 * id;
        y[3 * i + 2] = s2 * id;
        if (fj <= i) {
            double l = L[oj + i];
            t0 -= l * y[3 * i];
            t1 -= l * y[3 * i + 1];
            t2 -= l * y[3 * i + 2];
        }
        id = f->invDiag[j];
        y[3 * j] = t0 * id;
        y[3 * j + 1] = t1 * id;
        y[3 * j + 2] = t2 * id;
    }
    for (int i = i0; i < n; ++i) {
        long oi = f->off[i];
        double s0 = y[3 * i], s1 = y[3 * i + 1], s2 = y[3 * i + 2];
        for (int k = f->first[i]; k < i; ++k) {
            double l = L[oi + k];
            s0 -= l * y[3 * k];
            s1 -= l * y[3 * k + 1];
            s2 -= l * y[3 * k + 2];
        }
        double id = f->invDiag[i];
        y[3 * i] = s0 * id;
        y[3 * i + 1] = s1 * id;
        y[3 * i + 2] = s2 * id;
    }
    /* L^T x = y, column by column from the last */
    for (int i = n - 1; i >= 0; --i) {
        long oi = f->off[i];
        double id = f->invDiag[i];
        double x0 = y[3 * i] * id, x1 = y[3 * i + 1] * id, x2 = y[3 * i + 2] * id;
        y[3 * i] = x0;
        y[3 * i + 1] = x1;
        y[3 * i + 2] = x2;
        for (int k = f->first[i]; k < i; ++k) {
            double l = L[oi + k];
            y[3 * k] -= l * x0;
            y[3 * k + 1] -= l * x1;
            y[3 * k + 2] -= l * x2;
        }
    }
    for (int i = 0; i < n; ++i) memcpy(b + 3 * f->perm[i], y + 3 * i, 3 * sizeof(double));
}

long wsMassFactor_Entries(const wsMassFactor *f) { return f ? f->entries : 0; }

void wsMassFactor_Free(wsMassFactor *f)
{
    if (!f) return;
    wsFree(f->perm);
    wsFree(f->first);
    wsFree(f->off);
    wsFree(f->L);
    wsFree(f->invDiag);
    wsFree(f->work);
    wsFree(f);
}
