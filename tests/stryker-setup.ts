// Set up for the mutation runs only (stryker.vitest.config.ts's setupFiles).
// A mutant that breaks a property fails fast-check on its first bad input;
// shrinking that input to a smallest one helps a person reading a failure,
// not Stryker, which needs only "failed". Without this a broken kernel can
// spend longer shrinking than Stryker's timeout (twice the test's own time
// plus 5 s) and be reported as a timeout instead of a kill; with it, a
// timeout means a mutant that really did not finish (a loop that never ends).
import fc from 'fast-check';

fc.configureGlobal({ ...fc.readConfigureGlobal(), endOnFailure: true });
