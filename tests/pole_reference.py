#!/usr/bin/env python3
# Where the reference values of tests/test_pole.c come from: NEAT's C++ CartPole::step and
# CartPole::rk4 (experiments.cpp), transliterated line by line, run on the test's states.
#   python3 tests/pole_reference.py
import math
FORCE_MAG=10.0; GRAVITY=-9.8; LENGTH_1=0.5; LENGTH_2=0.05; MASSPOLE_1=0.1; MASSPOLE_2=0.01
MASSCART=1.0; MUP=0.000002; TAU=0.01
def step(action, st, derivs):
    force=(action-0.5)*FORCE_MAG*2
    costheta_1=math.cos(st[2]); sintheta_1=math.sin(st[2]); gsintheta_1=GRAVITY*sintheta_1
    costheta_2=math.cos(st[4]); sintheta_2=math.sin(st[4]); gsintheta_2=GRAVITY*sintheta_2
    ml_1=LENGTH_1*MASSPOLE_1; ml_2=LENGTH_2*MASSPOLE_2
    temp_1=MUP*st[3]/ml_1; temp_2=MUP*st[5]/ml_2
    fi_1=(ml_1*st[3]*st[3]*sintheta_1)+(0.75*MASSPOLE_1*costheta_1*(temp_1+gsintheta_1))
    fi_2=(ml_2*st[5]*st[5]*sintheta_2)+(0.75*MASSPOLE_2*costheta_2*(temp_2+gsintheta_2))
    mi_1=MASSPOLE_1*(1-(0.75*costheta_1*costheta_1)); mi_2=MASSPOLE_2*(1-(0.75*costheta_2*costheta_2))
    derivs[1]=(force+fi_1+fi_2)/(mi_1+mi_2+MASSCART)
    derivs[3]=-0.75*(derivs[1]*costheta_1+gsintheta_1+temp_1)/LENGTH_1
    derivs[5]=-0.75*(derivs[1]*costheta_2+gsintheta_2+temp_2)/LENGTH_2
def rk4(f,y,dydx):
    dym=[0]*6; dyt=[0]*6; yt=[0]*6; hh=TAU*0.5; h6=TAU/6.0
    for i in range(6): yt[i]=y[i]+hh*dydx[i]
    step(f,yt,dyt); dyt[0]=yt[1]; dyt[2]=yt[3]; dyt[4]=yt[5]
    for i in range(6): yt[i]=y[i]+hh*dyt[i]
    step(f,yt,dym); dym[0]=yt[1]; dym[2]=yt[3]; dym[4]=yt[5]
    for i in range(6):
        yt[i]=y[i]+TAU*dym[i]; dym[i]+=dyt[i]
    step(f,yt,dyt); dyt[0]=yt[1]; dyt[2]=yt[3]; dyt[4]=yt[5]
    return [y[i]+h6*(dydx[i]+dyt[i]+2.0*dym[i]) for i in range(6)]
def one_rk4(action, state):
    dydx=[0]*6; dydx[0]=state[1]; dydx[2]=state[3]; dydx[4]=state[5]
    step(action,state,dydx)
    return rk4(action,state,dydx)
# the reference cases of tests/test_pole.c
s0=[0,0,0.07,0,0,0]
d=[0]*6; d[0]=s0[1]; d[2]=s0[3]; d[4]=s0[5]; step(0.5,s0,d); print('deriv theta1=0.07 F=0:', ['%.17g'%v for v in d])
print('rk4 theta1=0.07 F=0:', ['%.17g'%v for v in one_rk4(0.5,s0)])
s1=[0.3,-0.2,0.05,0.4,-0.1,1.5]
print('rk4 mixed F=+10*0.5 (action 0.75):', ['%.17g'%v for v in one_rk4(0.75,s1)])
