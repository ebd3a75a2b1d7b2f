#include "output.h"
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "integrate.h"
#include "material.h"
#include "measure.h"
#include "soil.h"

static void path(char *buf, size_t n, const wsOutputFiles *o, const char *name, const char *suffix)
{
    snprintf(buf, n, "%s/%s%s", o->dir, name, suffix);
}

static FILE *openTmp(wsOutputFiles *o, const char *name, const char *mode)
{
    char p[2300];
    path(p, sizeof p, o, name, ".tmp");
    return fopen(p, mode);
}

static int commit(wsOutputFiles *o, const char *name, FILE *f)
{
    char a[2300], b[2300];
    int bad = 0;
    if (f) {
        if (ferror(f)) bad = 1;
        if (fclose(f) != 0) bad = 1;
    }
    path(a, sizeof a, o, name, ".tmp");
    path(b, sizeof b, o, name, "");
    if (bad || rename(a, b) != 0) {
        o->writeFailed = 1;
        return 1;
    }
    return 0;
}

static int makeDirs(const char *dir)
{
    char p[2048];
    snprintf(p, sizeof p, "%s", dir);
    for (char *c = p + 1; *c; ++c) {
        if (*c != '/') continue;
        *c = 0;
        if (mkdir(p, 0777) != 0 && errno != EEXIST) return 1;
        *c = '/';
    }
    if (mkdir(p, 0777) != 0 && errno != EEXIST) return 1;
    struct stat st;
    return stat(p, &st) != 0 || !S_ISDIR(st.st_mode);
}

static void writeInt32(FILE *f, int v)
{
    unsigned char b[4] = {(unsigned char)(v & 0xff), (unsigned char)((v >> 8) & 0xff),
                          (unsigned char)((v >> 16) & 0xff), (unsigned char)((v >> 24) & 0xff)};
    fwrite(b, 1, 4, f);
}

static void writeLE(FILE *f, const void *p, size_t size)
{
    /* little-endian on every host */
    const unsigned char *c = p;
    unsigned int one = 1;
    if (*(const unsigned char *)&one)
        fwrite(c, 1, size, f);
    else
        for (size_t i = 0; i < size; ++i) fputc(c[size - 1 - i], f);
}

wsStatus wsOutput_Open(wsOutputFiles *o, const wsModel *m, const char *dir, wsError *err)
{
    memset(o, 0, sizeof *o);
    snprintf(o->dir, sizeof o->dir, "%s", dir);
    if (makeDirs(dir)) {
        wsError_Set(err, dir, 0, "cannot create output folder");
        return ws_errIO;
    }
    o->history = openTmp(o, "history.csv", "w");
    if (!o->history) {
        wsError_Set(err, dir, 0, "cannot write history.csv: %s", strerror(errno));
        return ws_errIO;
    }
    fprintf(o->history, "time,phase,contact_area,lateral_deflection,torsional_deflection,hub_x,hub_y,hub_z,"
                        "hub_fx,hub_fy,hub_fz,hub_torque,kinetic_energy,internal_energy,contact_energy,"
                        "friction_energy,external_work,damping_energy\n");
    o->extra = openTmp(o, "history_extra.csv", "w");
    if (!o->extra) {
        wsError_Set(err, dir, 0, "cannot write history_extra.csv: %s", strerror(errno));
        return ws_errIO;
    }
    fprintf(o->extra, "time,contact_fx,contact_fy,contact_fz\n");
    if (m->soil) {
        o->soil = openTmp(o, "soil.csv", "w");
        if (!o->soil) {
            wsError_Set(err, dir, 0, "cannot write soil.csv: %s", strerror(errno));
            return ws_errIO;
        }
        fprintf(o->soil, "time,sinkage,motion_resistance,thrust,drawbar_pull,soil_fz,soil_energy\n");
    }
    if (m->output.strains) {
        o->strains = openTmp(o, "strains.bin", "wb");
        if (!o->strains) {
            wsError_Set(err, dir, 0, "cannot write strains.bin: %s", strerror(errno));
            return ws_errIO;
        }
        fwrite("WSSTRN01", 1, 8, o->strains);
        writeInt32(o->strains, m->nhex);
        writeInt32(o->strains, 6);
        writeInt32(o->strains, 0);
        writeInt32(o->strains, 0);
        for (int h = 0; h < m->nhex; ++h) writeInt32(o->strains, (int)m->mesh.elemLabel[m->hexElem[h]]);
        o->eps = wsAlloc((size_t)m->nhex * 6, sizeof(double));
        o->eps32 = wsAlloc((size_t)m->nhex * 6, sizeof(float));
    }
    if (m->output.watchSet >= 0) {
        o->watch = openTmp(o, "watch.csv", "w");
        if (!o->watch) {
            wsError_Set(err, dir, 0, "cannot write watch.csv: %s", strerror(errno));
            return ws_errIO;
        }
        fprintf(o->watch, "time,ux,uy,uz,rfx,rfy,rfz,fx,fy,fz\n");
    }
    if (m->output.frames > 0 && !m->output.elements && 0) o->nframes = 0;
    o->frameTimes = wsAlloc((size_t)m->output.frames + 1, sizeof(double));
    return ws_ok;
}

void wsOutput_History(wsOutputFiles *o, const wsModel *m)
{
    const wsHub *h = &m->hub;
    fprintf(
        o->history,
        "%.10g,%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
        m->t, wsModel_Phase(m, m->t), m->contact.areaInContact, m->lateral, m->torsional, m->hubPosN[0], m->hubPosN[1],
        m->hubPosN[2], h->present ? h->fx : 0.0, h->present ? h->fy : 0.0, h->present ? h->fz : 0.0,
        h->present ? h->torque : 0.0, m->ke, m->ie, m->ce, m->fricE, m->work, m->dampE + m->contactDampE);
    fprintf(o->extra, "%.10g,%.10g,%.10g,%.10g\n", m->t, m->contact.force[0], m->contact.force[1], m->contact.force[2]);
    if (o->soil) {
        const wsSoil *q = m->soil;
        fprintf(o->soil, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", m->t, q->sinkage, q->resistance, q->thrust,
                q->thrust - q->resistance, q->support, q->work);
    }
    if (o->watch) {
        const wsSet *s = &m->mesh.sets[m->output.watchSet];
        double u[3] = {0, 0, 0}, r[3] = {0, 0, 0}, f[3] = {0, 0, 0};
        for (int q = 0; q < s->n; ++q) {
            int i = s->idx[q];
            u[0] += (m->x[i] - m->X[i]) / s->n;
            u[1] += (m->y[i] - m->Y[i]) / s->n;
            u[2] += (m->z[i] - m->Z[i]) / s->n;
            r[0] += m->rx[i];
            r[1] += m->ry[i];
            r[2] += m->rz[i];
            /* applied loads = total minus internal minus gravity */
            f[0] += m->fx[i] - m->fix[i];
            f[1] += m->fy[i] - m->fiy[i];
            f[2] += m->fz[i] - m->fiz[i] + m->control.gravity * wsModel_LoadFactor(m, m->t) * m->massPhys[i];
        }
        fprintf(o->watch, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", m->t, u[0], u[1], u[2], r[0],
                r[1], r[2], f[0], f[1], f[2]);
    }
}

void wsOutput_Strains(wsOutputFiles *o, const wsModel *m)
{
    if (!o->strains) return;
    wsModel_HexStrains(m, o->eps);
    for (int k = 0; k < 6 * m->nhex; ++k) o->eps32[k] = (float)o->eps[k];
    double t = m->t;
    writeLE(o->strains, &t, 8);
    for (int k = 0; k < 6 * m->nhex; ++k) writeLE(o->strains, &o->eps32[k], 4);
}

void wsOutput_Frame(wsOutputFiles *o, const wsModel *m, int k)
{
    char name[64];
    snprintf(name, sizeof name, "frame_%04d.vtu", k);
    FILE *f = openTmp(o, name, "w");
    if (!f) {
        o->writeFailed = 1;
        return;
    }
    const wsMesh *me = &m->mesh;
    fprintf(
        f,
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    fprintf(f, "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%d\" NumberOfCells=\"%d\">\n", m->nn, me->ne);
    fprintf(f, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (int i = 0; i < m->nn; ++i) fprintf(f, "%.9g %.9g %.9g\n", m->x[i], m->y[i], m->z[i]);
    fprintf(f, "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for (int e = 0; e < me->ne; ++e) {
        int nen = wsElemNodeCount(me->elemType[e]);
        for (int a = 0; a < nen; ++a) fprintf(f, "%d%c", me->elemNode[8 * e + a], a + 1 < nen ? ' ' : '\n');
    }
    fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    long off = 0;
    for (int e = 0; e < me->ne; ++e) {
        off += wsElemNodeCount(me->elemType[e]);
        fprintf(f, "%ld\n", off);
    }
    fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for (int e = 0; e < me->ne; ++e)
        fprintf(f, "%d\n", me->elemType[e] == ws_elemHex8 ? 12 : me->elemType[e] == ws_elemShell4 ? 9 : 3);
    fprintf(f, "</DataArray>\n</Cells>\n<PointData>\n");
    fprintf(f, "<DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (int i = 0; i < m->nn; ++i)
        fprintf(f, "%.9g %.9g %.9g\n", m->x[i] - m->X[i], m->y[i] - m->Y[i], m->z[i] - m->Z[i]);
    fprintf(f,
            "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (int i = 0; i < m->nn; ++i) fprintf(f, "%.9g %.9g %.9g\n", m->vx[i], m->vy[i], m->vz[i]);
    fprintf(f, "</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    commit(o, name, f);
    if (k < m->output.frames + 1) o->frameTimes[k] = m->t;
    o->nframes = k + 1;
}

static void jsonString(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

static void jnum(FILE *f, const char *key, double v, int last)
{
    if (isfinite(v))
        fprintf(f, "  \"%s\": %.12g%s\n", key, v, last ? "" : ",");
    else
        fprintf(f, "  \"%s\": null%s\n", key, last ? "" : ",");
}

wsStatus wsOutput_Close(wsOutputFiles *o, const wsModel *m, int failed, double wall, wsError *err)
{
    commit(o, "history.csv", o->history);
    o->history = NULL;
    commit(o, "history_extra.csv", o->extra);
    o->extra = NULL;
    if (o->soil) {
        commit(o, "soil.csv", o->soil);
        o->soil = NULL;
    }
    if (o->strains) {
        commit(o, "strains.bin", o->strains);
        o->strains = NULL;
    }
    if (o->watch) {
        commit(o, "watch.csv", o->watch);
        o->watch = NULL;
    }
    if (m->output.frames > 0 && o->nframes > 0) {
        FILE *f = openTmp(o, "frames.pvd", "w");
        if (f) {
            fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
            for (int k = 0; k < o->nframes; ++k)
                fprintf(f, "<DataSet timestep=\"%.10g\" part=\"0\" file=\"frame_%04d.vtu\"/>\n", o->frameTimes[k], k);
            fprintf(f, "</Collection>\n</VTKFile>\n");
            commit(o, "frames.pvd", f);
        } else
            o->writeFailed = 1;
    }
    if (m->output.nodes) {
        FILE *f = openTmp(o, "nodes.csv", "w");
        if (f) {
            fprintf(f, "label,x0,y0,z0,ux,uy,uz,vx,vy,vz,rfx,rfy,rfz\n");
            for (int i = 0; i < m->nn; ++i)
                fprintf(f, "%ld,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
                        m->mesh.nodeLabel[i], m->X[i], m->Y[i], m->Z[i], m->x[i] - m->X[i], m->y[i] - m->Y[i],
                        m->z[i] - m->Z[i], m->vx[i], m->vy[i], m->vz[i], m->rx[i], m->ry[i], m->rz[i]);
            commit(o, "nodes.csv", f);
        } else
            o->writeFailed = 1;
    }
    if (m->output.elements) {
        FILE *f = openTmp(o, "elements.csv", "w");
        if (f) {
            double *eps = wsAlloc((size_t)m->nhex * 6, sizeof(double));
            wsModel_HexStrains(m, eps);
            fprintf(f, "label,e11,e22,e33,g12,g23,g31,s11,s22,s33,s12,s23,s31\n");
            for (int h = 0; h < m->nhex; ++h) {
                const double *C = m->mat[m->hexMat[h]].C, *e = eps + 6 * h;
                fprintf(f, "%ld", m->mesh.elemLabel[m->hexElem[h]]);
                for (int k = 0; k < 6; ++k) fprintf(f, ",%.12g", e[k]);
                for (int i = 0; i < 6; ++i) {
                    double s = 0.0;
                    for (int k = 0; k < 6; ++k) s += C[6 * i + k] * e[k];
                    fprintf(f, ",%.12g", s);
                }
                fprintf(f, "\n");
            }
            wsFree(eps);
            commit(o, "elements.csv", f);
        } else
            o->writeFailed = 1;
    }
    FILE *f = openTmp(o, "summary.json", "w");
    if (!f) {
        wsError_Set(err, o->dir, 0, "cannot write summary.json: %s", strerror(errno));
        return ws_errIO;
    }
    double drive = (double)(m->nDrive > 0 ? m->nDrive : 1), half = (double)(m->nDriveHalf > 0 ? m->nDriveHalf : 1);
    fprintf(f, "{\n  \"status\": \"%s\",\n  \"reason\": ", !failed ? "ok" : m->untrusted ? "untrusted" : "failed");
    if (failed)
        jsonString(f, m->failReason);
    else
        fprintf(f, "null");
    fprintf(f, ",\n  \"failure\": ");
    if (failed)
        jsonString(f, m->failure);
    else
        fprintf(f, "null");
    fprintf(f, ",\n  \"version\": ");
    jsonString(f, wsVersionString());
    fprintf(f, ",\n  \"steps\": %ld,\n", m->steps);
    jnum(f, "time", m->t, 0);
    jnum(f, "wall_time_s", wall, 0);
    jnum(f, "dt_stable", m->dtStable, 0);
    jnum(f, "dt_used", m->dt, 0);
    jnum(f, "added_mass", m->addedMass, 0);
    jnum(f, "added_mass_ratio", m->physMass > 0.0 ? m->addedMass / m->physMass : 0.0, 0);
    jnum(f, "added_mass_conventional_ratio", m->physMass > 0.0 ? m->addedMassLumped / m->physMass : 0.0, 0);
    jnum(f, "objective_start", wsMeasure_ObjectiveStart(m), 0);
    jnum(f, "max_lateral_deflection", m->maxLat, 0);
    jnum(f, "rms_contact_area", m->nDrive > 0 ? sqrt(m->sumArea2 / drive) : 0.0, 0);
    jnum(f, "max_torsional_deflection", m->maxTors, 0);
    jnum(f, "mean_hub_torque", m->sumTorque / half, 0);
    jnum(f, "mean_hub_fx", m->sumFx / half, 0);
    jnum(f, "mean_hub_fy", m->sumFy / half, 0);
    jnum(f, "final_hub_z", m->hub.present ? m->hubPosN[2] : 0.0, 0);
    jnum(f, "energy_error", m->energyError, 0);
    jnum(f, "energy_error_max", m->energyRef > 0.0 ? m->energyErrorPeak / m->energyRef : 0.0, 0);
    jnum(f, "ke_ie_ratio", m->ie > 0.0 ? m->ke / m->ie : 0.0, 0);
    if (m->soil) {
        /* the terramechanics ground (soil.h): means over the measured part of
         * the drive, or the last step's figures without a drive */
        const wsSoil *q = m->soil;
        double nq = (double)q->nMeasured, z = q->nMeasured ? q->sumSinkage / nq : q->sinkage;
        double r = q->nMeasured ? q->sumResistance / nq : q->resistance,
               t = q->nMeasured ? q->sumThrust / nq : q->thrust;
        jnum(f, "sinkage", z, 0);
        jnum(f, "motion_resistance", r, 0);
        jnum(f, "thrust", t, 0);
        jnum(f, "drawbar_pull", t - r, 0);
        jnum(f, "slip", q->slip, 0);
        jnum(f, "rolling_radius", q->radius, 0);
        jnum(f, "soil_energy", q->work, 0);
        fprintf(f, "  \"soil_cells\": %ld,\n", q->ncell);
    }
    /* the settled-equilibrium checks (equilibrium.h): null where they do not apply */
    const wsEquilibrium *q = &m->equilibrium;
    int eq = q->applies && q->settleSeen;
    jnum(f, "settle_force_balance", eq ? q->settleBalance : NAN, 0);
    jnum(f, "settle_ke_ie_ratio", eq ? q->settleKeIe : NAN, 0);
    jnum(f, "settle_force_swing", eq ? q->settleSwing : NAN, 0);
    jnum(f, "measured_force_balance", eq ? q->measuredBalance : NAN, 0);
    jnum(f, "final_ke_ie_ratio_relative", eq ? q->finalKeIe : NAN, 0);
    fprintf(f, "  \"failed_checks\": [");
    for (const char *p = q->failed; *p;) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        fprintf(f, "%s\"%.*s\"", p == q->failed ? "" : ", ", (int)len, p);
        p += len + (e ? 1 : 0);
    }
    fprintf(f, "],\n");
    fprintf(f, "  \"n_elements\": %d,\n  \"n_nodes\": %d,\n", m->mesh.ne, m->nn);
    jnum(f, "penalty", m->contact.penalty, 0);
    /* how the selective mass matrix was solved: factor, iterations, or none to solve */
    fprintf(f, "  \"mass_solver\": \"%s\",\n", m->massFactor ? "cholesky" : m->nsms > 0 ? "cg" : "lumped");
    fprintf(
        f,
        "  \"profile\": {\"build\": %.4g, \"gather\": %.4g, \"kernel\": %.4g, \"scatter\": %.4g, \"contact\": %.4g, "
        "\"accelerations\": %.4g, \"boundary\": %.4g, \"update\": %.4g, \"measure\": %.4g, \"output\": %.4g, "
        "\"total\": %.4g}\n}\n",
        m->prof.build, m->prof.gather, m->prof.kernel, m->prof.scatter, m->prof.contact, m->prof.accel, m->prof.bc,
        m->prof.update, m->prof.measure, m->prof.output, m->prof.total);
    if (commit(o, "summary.json", f) || o->writeFailed) {
        wsError_Set(err, o->dir, 0, "cannot write the output files");
        return ws_errIO;
    }
    wsFree(o->frameTimes);
    wsFree(o->eps);
    wsFree(o->eps32);
    return ws_ok;
}
