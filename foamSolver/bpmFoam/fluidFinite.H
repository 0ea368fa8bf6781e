// After the fluid solution of a time step: p and U finite in every cell,
// or the run stops here, before anything of this time is written, naming
// the field, the cell and its centre (with floating-point trapping on,
// FOAM_SIGFPE, OpenFOAM's handler stops the run at the operation that
// overflowed first; bpmFoam's message before its stack trace says when,
// fpeMessage). The last write stays as it was.
{
    label badCell = -1;
    word badField;
    forAll(p, celli)
    {
        if (!std::isfinite(p[celli]))
        {
            badCell = celli;
            badField = p.name();
            break;
        }
    }
    if (badCell < 0)
    {
        forAll(U, celli)
        {
            const vector& u = U[celli];
            if
            (
                !std::isfinite(u.x()) || !std::isfinite(u.y())
             || !std::isfinite(u.z())
            )
            {
                badCell = celli;
                badField = U.name();
                break;
            }
        }
    }

    if (returnReduce(badCell >= 0, orOp<bool>()))
    {
        if (badCell >= 0)
        {
            Pout<< "bpmFoam: " << badField << " = "
                << (badField == p.name() ? Foam::name(p[badCell])
                  : Foam::name(mag(U[badCell])))
                << " in cell " << badCell << " at " << mesh.C()[badCell]
                << endl;
        }
        FatalErrorInFunction
            << "The fluid diverged at time " << runTime.timeName()
            << ": " << (badCell >= 0 ? badField : word("p or U"))
            << " is not finite in cell " << badCell
            << (badCell >= 0 ? " at " + Foam::name(mesh.C()[badCell]) : "")
            .c_str()
            << " (processor " << Pstream::myProcNo() << ")" << nl
            << "    A fluid time step too large for the coupling, or a"
            << " sample that came apart (see the wall stresses and breaks"
            << " above). Nothing of this time is written; the last time"
            << " written (or started from), " << lastWriteTime
            << ", is intact"
            << exit(FatalError);
    }
}
