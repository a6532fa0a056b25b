/* glibc's scalar exp, expm1, tanh, log and pow against their 4-lane AVX2 versions (libmvec), per value: the
   best of 7 passes over 1,024 arguments, 2,000 times each. Built and run by benchmarks/vector_math.py. */
#include <math.h>
#include <stdio.h>
#include <time.h>
#include <immintrin.h>
__m256d _ZGVdN4v_exp(__m256d);
__m256d _ZGVdN4v_expm1(__m256d);
__m256d _ZGVdN4v_tanh(__m256d);
__m256d _ZGVdN4v_log(__m256d);
__m256d _ZGVdN4vv_pow(__m256d, __m256d);
static double now(void){struct timespec t;clock_gettime(CLOCK_MONOTONIC,&t);return t.tv_sec+1e-9*t.tv_nsec;}
#define N 1024
double xs[N], ys[N];
int main(void){
  for(int i=0;i<N;i++){xs[i]=-3.0+6.0*i/N; ys[i]=0.5+1.5*i/N;}
  const char* names[5]={"exp","expm1","tanh","log","pow"};
  for(int f=0;f<5;f++){
    volatile double sink=0; double best_s=1e9,best_v=1e9;
    for(int rep=0;rep<7;rep++){
      double t0=now(); double acc=0;
      for(int r=0;r<2000;r++) for(int i=0;i<N;i++){double x=xs[i]+1e-9*r, y=ys[i];
        acc+= f==0?exp(x):f==1?expm1(x):f==2?tanh(x):f==3?log(y+x*x):pow(y+x*x,1.4);}
      double t1=now(); sink+=acc;
      __m256d va=_mm256_setzero_pd();
      for(int r=0;r<2000;r++) for(int i=0;i<N;i+=4){
        __m256d x=_mm256_add_pd(_mm256_loadu_pd(xs+i),_mm256_set1_pd(1e-9*r)), y=_mm256_loadu_pd(ys+i);
        __m256d v= f==0?_ZGVdN4v_exp(x):f==1?_ZGVdN4v_expm1(x):f==2?_ZGVdN4v_tanh(x):
                   f==3?_ZGVdN4v_log(_mm256_add_pd(y,_mm256_mul_pd(x,x))):_ZGVdN4vv_pow(_mm256_add_pd(y,_mm256_mul_pd(x,x)),_mm256_set1_pd(1.4));
        va=_mm256_add_pd(va,v);}
      double t2=now(); double o[4]; _mm256_storeu_pd(o,va); sink+=o[0];
      double s=(t1-t0)/(2000.0*N)*1e9, v=(t2-t1)/(2000.0*N)*1e9;
      if(s<best_s)best_s=s; if(v<best_v)best_v=v;
    }
    printf("%-6s scalar %.2f ns/value, libmvec 4 lanes %.2f ns/value: %.2f x\n",names[f],best_s,best_v,best_s/best_v);
  }
  return 0;
}
