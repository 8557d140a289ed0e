/* The ray every wtcheck C ABI passes: org + t dir, for t in the open range (tnear, tfar). */
#ifndef WTCHECK_RAY_H
#define WTCHECK_RAY_H

typedef struct { float org[3]; float dir[3]; float tnear; float tfar; } wtcheck_ray;

#endif /* WTCHECK_RAY_H */
